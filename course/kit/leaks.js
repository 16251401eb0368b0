// What the starter kit must never ship: a solution marker, or GLSL that evaluates one of the
// lessons' formulas (handout, sections 3–5), anywhere in the project's own files — the stripped
// pages, js/, the hand-in page, the student README. Checked line by line so the build can say
// where. three.js itself (node_modules) is a public library and carries its own shading code;
// it is not the project's to police.

// A marker is looked for on every line of every text file. The formulas are looked for where
// GLSL can be: the shader tags of a page (comments included: a formula written in a GLSL
// comment gives the answer away just as well) and the code of a JavaScript module (shaders live
// in its strings; its own comments may name reflect() without evaluating anything). The task
// boxes of the pages say "r = reflect(v, n)" as the handout does: that is the exercise, not
// its answer, and they are outside the shader tags.
const MARKER = { what: 'a solution marker', pattern: /\b(BEGIN|END) SOLUTION\b/ };
export const LEAK_RULES = [
  // Blinn-Phong's specular term (section 3): a power of n·h, however the variables are named.
  {
    what: 'the Blinn-Phong specular power of n·h',
    pattern: /\bpow\s*\(\s*(max\s*\(\s*|clamp\s*\(\s*)?(dot\s*\(\s*\w+\s*,\s*(h|H|half\w*|halfway\w*|\w*[hH]alf\w*)\s*\)|dot\s*\(\s*(h|H|half\w*|halfway\w*)\s*,|n_?[dD]ot_?[hH]\b|NdotH\b|dotNH\b)/,
  },
  // The mirror direction (section 4): reflect() of any vector, which in these lessons can only be the view vector.
  { what: 'reflect( of a view vector (the mirror direction)', pattern: /\breflect\s*\(/ },
  // The tangent-space normal map decode (section 5): texel * 2 - 1, and the TBN matrix.
  {
    what: 'a tangent-space normal-map decode',
    pattern: /(\btexture(2D)?\s*\(\s*normalMap\b[^;]*\)[^;]*\*\s*2(\.0*)?\s*-\s*(vec3\s*\(\s*)?1(\.0*)?)|(\b2(\.0*)?\s*\*\s*texture(2D)?\s*\(\s*normalMap\b)|\bmat3\s*\(\s*\w*[tT]\w*\s*,\s*\w*[bB]\w*\s*,\s*\w*[nN]\w*\s*\)/,
  },
];

const TEXT = /\.(html|js|mjs|css|json|md|txt|glsl|vert|frag)$/;
const SHADER_TAG = /<script[^>]*type=["']x-shader\/[^"']*["'][^>]*>([\s\S]*?)<\/script>/g;

/** The lines of `text` that may hold GLSL, as [lineNumber, text] (1-based). */
function glslLines(file, text) {
  const lines = text.split('\n');
  if (/\.html$/.test(file)) {
    const keep = new Set();
    for (const m of text.matchAll(SHADER_TAG)) {
      const first = text.slice(0, m.index + m[0].indexOf('>') + 1).split('\n').length;
      m[1].split('\n').forEach((_, i) => keep.add(first + i));
    }
    return lines.map((l, i) => [i + 1, l]).filter(([n]) => keep.has(n));
  }
  if (/\.(js|mjs|glsl|vert|frag)$/.test(file)) {
    // Line comments of JavaScript only (a // inside a GLSL string's line is GLSL's own comment,
    // and stays): a line whose first non-blank characters are // is the module's comment.
    return lines.map((l, i) => [i + 1, l]).filter(([, l]) => !/^\s*(\/\/|\*|\/\*)/.test(l));
  }
  return [];
}

/**
 * The leaks in a set of files (Map: relative path -> string | Buffer): [{ file, line, what, text }],
 * line 1-based. Files outside node_modules/ whose names look like text are read.
 */
export function findLeaks(files) {
  const found = [];
  for (const [file, content] of files) {
    if (file.startsWith('node_modules/') || !TEXT.test(file)) continue;
    const text = String(content);
    text.split('\n').forEach((l, i) => {
      if (MARKER.pattern.test(l)) found.push({ file, line: i + 1, what: MARKER.what, text: l.trim() });
    });
    for (const [line, l] of glslLines(file, text)) {
      for (const { what, pattern } of LEAK_RULES) if (pattern.test(l)) found.push({ file, line, what, text: l.trim() });
    }
  }
  return found;
}

/** Throws, naming file and line of each, when `files` would leak an answer. */
export function refuseLeaks(files) {
  const leaks = findLeaks(files);
  if (leaks.length === 0) return;
  const list = leaks.map((l) => `  ${l.file}:${l.line}: ${l.what}: ${l.text.slice(0, 100)}`).join('\n');
  throw new Error(`course/kit/leaks.js: the kit would ship ${leaks.length} answer${leaks.length === 1 ? '' : 's'}; ` +
    `remove them from those files (or keep that code out of the shipped folders):\n${list}`);
}
