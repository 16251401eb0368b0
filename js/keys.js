// Every state key of a lesson page, declared once: how the URL spells it (parse/format), its
// default and range, the uniform it feeds, how it applies, the panel folder it sits in and its
// labels. The order of the rows is the order keys are applied (the mesh before the helpers drawn
// on it) and the order of the panel. URL parameters, the panel and lab.set() all read this table
// (README, "Test API"). No DOM, so Node tests import it.
//
// A row's `uniform` is the one place a uniform is named: the lesson material
// has it on every page whose shaders declare it. Slider values are kept in slider units (log2
// where `log2` is set), exactly as the URL carries them; the row's apply function turns them
// into what the shader receives.

import {
  setUniform,
  resizeArrays,
  bindTexture,
  drawHelpers,
  loadMeshFile,
  chooseMaterial,
  showEnvironment,
  showAxes,
  placeCamera,
  inspectVariable,
  watchFile,
} from './apply.js';
import { parseSize } from '../lesson/url.js';

export const bool = { parse: (s) => s === '1' || s === 'true', format: (v) => (v ? '1' : '0') };
export const text = { parse: (s) => s, format: (v) => v };
export const number = { parse: Number, format: (v) => String(Number(v.toPrecision(6))) };
export const choice = (values) => ({ ...text, values });
const vector = {
  parse: (s) => s.split(',').map(Number),
  format: (v) => v.map((x) => Number(x.toFixed(4))).join(','),
};
// lights=x,y,z,r,g,b;x,y,z,r,g,b — world positions and linear colours, replacing the course's
// two lights (a light on the surface, inside the mesh: the accuracy sweeps use it).
const lightList = {
  parse: (s) =>
    s.split(';').map((light) => {
      const n = light.split(',').map(Number);
      if (n.length !== 6 || !n.every(Number.isFinite)) throw new Error('params: lights must be x,y,z,r,g,b groups separated by ;');
      return { position: n.slice(0, 3), color: n.slice(3) };
    }),
  format: (v) => v.map((l) => [...l.position, ...l.color].join(',')).join(';'),
  check: (v) =>
    v === null ||
    (Array.isArray(v) &&
      v.length > 0 &&
      v.every((l) => [l.position, l.color].every((p) => Array.isArray(p) && p.length === 3 && p.every(Number.isFinite)))),
  expected: 'a non-empty list of { position: [x, y, z], color: [r, g, b] }',
};
// WxH in pixels, e.g. 512x512, read by the lesson core's one parser of it.
const size = {
  parse: (s) => {
    const { width, height } = parseSize(s);
    return [width, height];
  },
  format: (v) => v.join('x'),
  check: (v) => v === null || (Array.isArray(v) && v.length === 2 && v.every((n) => Number.isInteger(n) && n > 0 && n <= 8192)),
  expected: 'WIDTHxHEIGHT in pixels, e.g. 512x512',
};

const label = (en, es) => ({ en, es });
// A whole number from `min` up (the inspector's statement and iteration).
const integer = (min) => ({
  parse: Number,
  format: (v) => String(v),
  check: (v) => Number.isInteger(v) && v >= min,
  expected: `a whole number from ${min}`,
});

// Handbook of the columns: apply, the function that makes the value act (one per kind of
// row), or readAt instead for a value that is only read ('start': once when the page
// starts; 'frame': before every frame); folder: the panel folder (null: URL and lab.set only);
// uniform: the uniform(s) the row sets; define: the #define holding the
// length of the row's array uniforms (an array's size is a constant expression, GLSL ES 1.00
// section 4.1.9). The handout's sections: the lights (3), exposure (2), roughness holding 1/m
// (3, footnote 3), bumpiness (5).
export const KEYS = {
  lights: {
    ...lightList,
    default: null,
    uniform: ['lightPositions', 'lightColors'],
    define: 'NUM_LIGHTS',
    apply: resizeArrays,
    folder: null,
  },
  mesh: {
    ...text,
    default: 'sphere',
    apply: loadMeshFile,
    folder: 'model',
    label: label('Mesh', 'Malla'),
    tip: label(
      'The OBJ mesh drawn with your shaders (fitted to a sphere of radius 1).',
      'La malla OBJ que se dibuja con tus shaders (ajustada a una esfera de radio 1).',
    ),
  },
  texture: {
    ...text,
    default: 'none',
    uniform: 'diffuseTexture',
    apply: bindTexture,
    folder: 'textures',
    label: label('Diffuse texture', 'Textura difusa'),
    tip: label(
      'The image bound to uniform sampler2D diffuseTexture (stored in sRGB).',
      'La imagen asignada a uniform sampler2D diffuseTexture (guardada en sRGB).',
    ),
  },
  normalMap: {
    ...text,
    default: 'none',
    uniform: 'normalMap',
    apply: bindTexture,
    folder: 'textures',
    label: label('Normal map', 'Mapa de normales'),
    tip: label(
      'The image bound to uniform sampler2D normalMap (tangent space, green down).',
      'La imagen asignada a uniform sampler2D normalMap (espacio tangente, verde hacia abajo).',
    ),
  },
  envMap: {
    ...text,
    default: 'none',
    uniform: 'environmentMap',
    apply: bindTexture,
    folder: 'textures',
    label: label('Environment map', 'Mapa de entorno'),
    tip: label('The cube map bound to uniform samplerCube environmentMap.', 'El cube map asignado a uniform samplerCube environmentMap.'),
  },
  showEnvironment: {
    ...bool,
    default: false,
    apply: showEnvironment,
    folder: 'view',
    label: label('Show environment', 'Mostrar entorno'),
    tip: label(
      'Draws the cube map behind the mesh, fixed to the camera like the reflection.',
      'Dibuja el cube map detrás de la malla, fijo a la cámara como el reflejo.',
    ),
  },
  axes: {
    ...bool,
    default: true,
    apply: showAxes,
    folder: 'view',
    label: label('Show axes', 'Mostrar ejes'),
    tip: label('World axes: x red, y green, z blue, length 1.5.', 'Ejes del mundo: x rojo, y verde, z azul, longitud 1.5.'),
  },
  wireframe: {
    ...bool,
    default: false,
    apply: chooseMaterial,
    folder: 'view',
    label: label('Wireframe', 'Alambre (wireframe)'),
    tip: label("Draws the triangles' edges only.", 'Dibuja sólo las aristas de los triángulos.'),
  },
  normals: {
    ...bool,
    default: false,
    apply: drawHelpers,
    folder: 'view',
    label: label('Show normals', 'Mostrar normales'),
    tip: label(
      'Draws each vertex normal (attribute normal) as a yellow line.',
      'Dibuja la normal de cada vértice (attribute normal) como una línea amarilla.',
    ),
  },
  showTangents: {
    ...bool,
    default: false,
    apply: drawHelpers,
    folder: 'view',
    label: label('Show tangents', 'Mostrar tangentes'),
    tip: label(
      'Draws each vertex tangent (attribute tangent) as a cyan line.',
      'Dibuja la tangente de cada vértice (attribute tangent) como una línea cian.',
    ),
  },
  normalLength: {
    ...number,
    default: 0.3,
    min: 0.02,
    max: 0.5,
    apply: drawHelpers,
    folder: 'view',
    label: label('Normal length', 'Longitud de normales'),
    tip: label('Length of the normal and tangent lines.', 'Longitud de las líneas de normales y tangentes.'),
  },
  fixLights: {
    ...bool,
    default: false,
    readAt: 'frame',
    folder: 'view',
    label: label('Fix lights to camera', 'Fijar luces a la cámara'),
    tip: label(
      "Uses the lights' world positions as view-space positions: the lights move with the camera.",
      'Usa las posiciones de las luces en el mundo como posiciones en espacio de cámara: las luces se mueven con la cámara.',
    ),
  },
  debugView: {
    ...text,
    default: 'none',
    apply: chooseMaterial,
    folder: 'view',
    label: label('Debug view', 'Vista de depuración'),
    tip: label(
      'Shows a value as colour instead of your shader, which is left untouched.',
      'Muestra un valor como color en lugar de tu shader, que no se modifica.',
    ),
  },
  exposure: {
    ...number,
    default: 14,
    min: 10,
    max: 18,
    log2: true,
    uniform: 'exposure',
    apply: setUniform,
    folder: 'shading',
    label: label('Exposure (log2)', 'Exposición (log2)'),
    tip: label(
      'uniform float exposure = 2^value: scales the light before to_sRGB.',
      'uniform float exposure = 2^valor: escala la luz antes de to_sRGB.',
    ),
  },
  roughness: {
    ...number,
    default: -8,
    min: -16,
    max: 0,
    log2: true,
    uniform: 'roughness',
    apply: setUniform,
    folder: 'shading',
    label: label('Roughness (log2)', 'Rugosidad (log2)'),
    tip: label(
      'uniform float roughness = 2^value, which holds 1/m (m: Blinn-Phong exponent).',
      'uniform float roughness = 2^valor, que contiene 1/m (m: exponente de Blinn-Phong).',
    ),
  },
  bumpiness: {
    ...number,
    default: 0,
    min: -4,
    max: 4,
    log2: true,
    uniform: 'bumpiness',
    apply: setUniform,
    folder: 'shading',
    label: label('Bumpiness (log2)', 'Relieve (log2)'),
    tip: label(
      "uniform float bumpiness = 2^value: multiplies the normal map's x and y.",
      'uniform float bumpiness = 2^valor: multiplica x e y del mapa de normales.',
    ),
  },
  // The inspector (js/inspector/): a variable of the student's shaders shown as colour, as the
  // handout's debugging advice says. Its rows resolve once the inspector has its program (it
  // loads the parser on first use), so the frame drawn after them shows the variable.
  inspect: {
    ...text,
    default: '',
    apply: inspectVariable,
    folder: 'inspect',
    label: label('Variable', 'Variable'),
    tip: label(
      'A variable of your fragment shader, shown over the mesh as colour; your shader is not changed.',
      'Una variable de tu fragment shader, mostrada como color sobre la malla; tu shader no se modifica.',
    ),
  },
  inspectAt: {
    ...integer(0),
    default: 0,
    apply: inspectVariable,
    folder: 'inspect',
    label: label('After statement', 'Tras la sentencia'),
    tip: label(
      'The statement after which the value is taken (the last one that sets it by default).',
      'La sentencia tras la que se toma el valor (por defecto, la última que la asigna).',
    ),
  },
  inspectIteration: {
    ...integer(-1),
    default: -1,
    apply: inspectVariable,
    folder: 'inspect',
    label: label('Loop iteration', 'Iteración del bucle'),
    tip: label(
      'Inside a loop: the value in that iteration only (the loop index equals it); "every" keeps the last.',
      'Dentro de un bucle: el valor sólo en esa iteración (cuando el índice vale eso); "todas" deja la última.',
    ),
  },
  inspectAs: {
    ...choice(['auto', 'raw', 'length', 'x', 'y', 'z', 'w']),
    default: 'auto',
    apply: inspectVariable,
    folder: 'inspect',
    valueLabels: {
      auto: label('0.5 + 0.5·v (vectors), scale (floats)', '0.5 + 0.5·v (vectores), escala (floats)'),
      raw: label('v as RGB, clamped to [0, 1]', 'v como RGB, recortado a [0, 1]'),
      length: label('length |v| as a float', 'longitud |v| como float'),
      x: label('x', 'x'),
      y: label('y', 'y'),
      z: label('z', 'z'),
      w: label('w', 'w'),
    },
    label: label('Show as', 'Mostrar como'),
    tip: label(
      'How the value becomes colour: a vector as 0.5 + 0.5·v or raw, its length or one component on the signed scale.',
      'Cómo se convierte el valor en color: un vector como 0.5 + 0.5·v o tal cual, su longitud o una componente en la escala con signo.',
    ),
  },
  inspectColumn: {
    ...integer(-1),
    default: 0,
    apply: inspectVariable,
    folder: 'inspect',
    label: label('Matrix column', 'Columna de la matriz'),
    tip: label(
      'A matrix is shown one column at a time (0 is the first), or with -1 applied to the vector below.',
      'Una matriz se muestra columna a columna (0 es la primera), o con -1 aplicada al vector de abajo.',
    ),
  },
  inspectVector: {
    ...text,
    default: '0,0,1',
    apply: inspectVariable,
    folder: 'inspect',
    check: (v) => {
      const parts = String(v).split(',');
      return parts.length <= 4 && parts.every((x) => x.trim() !== '' && Number.isFinite(Number(x)));
    },
    expected: 'one to four numbers separated by commas, e.g. 0,0,1 (missing ones are 0)',
    label: label('Matrix × vector', 'Matriz × vector'),
    tip: label(
      'With column -1: the matrix times this vector (x,y,z,w; missing ones are 0), e.g. 0,0,1 through the tangent-to-view matrix gives its normal.',
      'Con la columna -1: la matriz por este vector (x,y,z,w; los que falten valen 0), p. ej. 0,0,1 por la matriz tangente→cámara da su normal.',
    ),
  },
  inspectRange: {
    ...text,
    default: 'auto',
    apply: inspectVariable,
    folder: 'inspect',
    check: (v) => v === 'auto' || (Number(v) > 0 && Number.isFinite(Number(v))),
    expected: "'auto' or a positive number R (the scale runs from -R to R)",
    label: label('Scale range ±R', 'Rango de la escala ±R'),
    tip: label(
      'auto: from the values on screen; a number R fixes the scale to -R … R.',
      'auto: según los valores en pantalla; un número R fija la escala a -R … R.',
    ),
  },
  watch: {
    ...bool,
    default: true,
    apply: watchFile,
    folder: 'tools',
    label: label('Watch the file', 'Vigilar el fichero'),
    tip: label(
      "Reloads the shaders when you save this page's file (checked twice a second while the tab is visible).",
      'Recarga los shaders cuando guardas el fichero de esta página (lo mira dos veces por segundo mientras la pestaña está visible).',
    ),
  },
  camera: { ...vector, default: [0, 0, 5], length: 3, apply: placeCamera, folder: null },
  size: { ...size, default: null, readAt: 'start', folder: null },
  // 0: the canvas without multisampling, which WebGL leaves to the browser (WebGL 2.0 spec,
  // section 5.2: antialias is a request); the self-check's calibration draws both ways.
  antialias: { ...bool, default: true, readAt: 'start', folder: null },
  ui: { ...bool, default: true, readAt: 'start', folder: null },
  lang: { ...text, default: '', readAt: 'start', folder: null },
};

// Panel folders in the order they appear, with their titles.
export const FOLDERS = {
  model: label('Model', 'Modelo'),
  textures: label('Textures', 'Texturas'),
  view: label('View', 'Vista'),
  shading: label('Shading', 'Sombreado'),
  inspect: label('Inspect', 'Inspeccionar'),
  tools: label('Tools', 'Herramientas'),
};
