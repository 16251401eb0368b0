// The README a student finds at the top of the kit: how to serve it, what to edit, how to hand
// in. Spanish first (the course language), then English.

export function studentReadme({ lessons }) {
  const list = lessons.map((p) => `- \`${p}\``).join('\n');
  return `# Práctica 03 — Programación de shaders · Shader programming

## Español

### Cómo abrir las páginas
Los navegadores no cargan módulos ni texturas desde \`file://\`. En esta carpeta, ejecuta:

    python3 -m http.server 8000

y abre <http://localhost:8000/simpleTexture.html> (con Python 2: \`python -m SimpleHTTPServer 8000\`).
No hace falta instalar nada más: three.js y lil-gui vienen en \`node_modules/\`.

### Qué editar
Solo el código de los *shaders* (las etiquetas \`<script type="x-shader/...">\`) de:

${list}

Cada \`// TODO\` indica qué falta; mientras tanto el objeto se pinta de magenta.
\`simpleTexture.html\` es el ejemplo completo (sección 2 del guion). No cambies el JavaScript:
al corregir solo se usa el texto de los shaders.

### Cómo entregar
Con el servidor en marcha, abre <http://localhost:8000/handin/index.html>. La página
compila tus shaders (y te dice en qué línea del HTML hay un error), los compara con las imágenes
de referencia de \`handin/references/\` (solo orientativo), te pide el grupo, los autores con
sus horas, las decisiones de diseño y las fuentes consultadas, y descarga
\`VID_practica03_GrupoXX.zip\` con las páginas y el readme. Sube ese zip a Moodle.

Si tienes Node: \`npm run handin -- --group XX --readme LEEME.md\` hace lo mismo (el readme con el
formato que genera la página: secciones \`## Autores\`, \`## Decisiones de diseño\`,
\`## Fuentes consultadas\`, y cada autor como \`- Nombre: 10 h\`).

## English

### Opening the pages
Browsers do not load modules or textures from \`file://\`. In this folder, run:

    python3 -m http.server 8000

and open <http://localhost:8000/simpleTexture.html>. Nothing else to install: three.js and
lil-gui are in \`node_modules/\`.

### What to edit
Only the shader code (the \`<script type="x-shader/...">\` tags) of the pages listed above. Each
\`// TODO\` says what is missing; until then the object is painted magenta. \`simpleTexture.html\`
is the complete example. Do not change the JavaScript: grading uses only the shaders' text.

### Handing in
With the server running, open <http://localhost:8000/handin/index.html>. It compiles your
shaders (showing the HTML line of any error), compares them with the reference images (a
self-check only), asks for the group, the authors and their hours, design decisions and sources,
and downloads \`VID_practica03_GrupoXX.zip\`. Upload that zip to Moodle. With Node:
\`npm run handin -- --group XX --readme README-group.md\`.
`;
}
