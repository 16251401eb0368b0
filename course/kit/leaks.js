// What the starter kit must never ship: a solution marker, or GLSL that evaluates one of the
// lessons' formulas (handout, sections 3–5), anywhere in the project's own files — the stripped
// pages, js/, the hand-in page, the student README. three.js itself (node_modules) is a public
// library with its own shading code; it is not the project's to police.
//
// A marker is looked for on every line of every text file. The formulas are looked for where
// GLSL can be: the shader tags of a page and the string literals of a JavaScript module
// (comments inside the GLSL included: a formula written in a GLSL comment gives the answer away
// just as well). The task boxes of the pages say "r = reflect(v, n)" as the handout does: that
// is the exercise, not its answer, and it is outside the shader tags. GLSL is read a statement
// at a time (up to `;`, `{` or `}`), so a formula split over lines is still one formula.
// That cut, not the project's GLSL parser (parseGlsl): a string literal of a module holds
// a piece of GLSL (a statement, an expression, a function with `${...}` in it), not a whole
// shader the parser would read, and a formula in a comment must be seen, not skipped as
// whitespace (the GLSL readers' unit tests show the parser refusing such pieces).
import { findShaderTags } from '../../lesson/shader-tags.js';

const MARKER = { what: 'a solution marker', pattern: /\b(BEGIN|END) SOLUTION\b/ };
const H = String.raw`(?:\bh\b|\bH\b|[hH]alf\w*|\w*[hH]alfway\w*|\w*[hH]alf[vV]\w*|normalize\s*\(\s*\w+\s*\+\s*\w+\s*\))`;

export const LEAK_RULES = [
  {
    // Blinn-Phong's specular term (section 3): a power whose base is n·h, however it is spelled.
    what: 'the Blinn-Phong specular power of n·h',
    test: (code) =>
      powBases(code).some(
        (base) =>
          (/\bdot\s*\(/.test(base) && new RegExp(H).test(base)) ||
          /\b(n_?[dD]ot_?[hH]|[nN]o[hH]|dot_?[nN][hH]|n_?[hH]|NH|cosNH|cos_?[tT]heta_?[hH])\b/.test(base),
      ),
  },
  {
    // The mirror direction (section 4): reflect(), or the reflection written out, I - 2 (n·I) n.
    what: 'reflect( of a view vector (the mirror direction)',
    test: (code) =>
      /(?<![.\w])reflect\s*\(/.test(code) ||
      /\b2(\.0*)?\s*\*\s*dot\s*\([^()]*\)\s*\*\s*\w+|\bdot\s*\([^()]*\)\s*\*\s*2(\.0*)?\s*\*\s*\w+/.test(code),
  },
  {
    // The tangent-space normal-map decode (section 5): texel * 2 - 1 (or - 0.5, x 2), and the
    // tangent frame applied to it, as a mat3(T, B, N) or written out T*x + B*y + N*z.
    what: 'a tangent-space normal-map decode',
    test: (code) => {
      const sample = /\btexture(2D)?\s*\(\s*normalMap\b/.test(code);
      const bare = code.replace(/\bnormalize\s*\(\s*(\w+)\s*\)/g, '$1');
      return (
        (sample && (/\*\s*2(\.0*)?\b|\b2(\.0*)?\s*\*/.test(code) || /-\s*(vec[34]\s*\(\s*)?0?\.50*\b/.test(code))) ||
        /\bmat3\s*\(\s*\w*[tT]\w*\s*,\s*\w*[bB]\w*\s*,\s*\w*[nN]\w*\s*\)/.test(bare) ||
        /\b\w*[tT]\w*\s*\*\s*\w+\.[xr]\s*\+\s*\w*[bB]\w*\s*\*\s*\w+\.[yg]\s*\+\s*\w*[nN]\w*\s*\*\s*\w+\.[zb]\b/.test(bare)
      );
    },
  },
];

/** The first arguments of every pow( in `code`, read to the comma at its own depth. */
function powBases(code) {
  const bases = [];
  for (const m of code.matchAll(/\bpow\s*\(/g)) {
    let depth = 0;
    let i = m.index + m[0].length;
    const start = i;
    for (; i < code.length; i++) {
      if (code[i] === '(') depth++;
      else if (code[i] === ')') {
        if (depth === 0) break;
        depth--;
      } else if (code[i] === ',' && depth === 0) break;
    }
    bases.push(code.slice(start, i));
  }
  return bases;
}

const TEXT = /\.(html|js|mjs|css|json|md|txt|glsl|vert|frag)$/;

/** The string literals of a JavaScript module, as [offset, text]: where its GLSL lives. */
function stringLiterals(source) {
  const found = [];
  for (let i = 0; i < source.length; i++) {
    const c = source[i];
    const end = (at) => (at < 0 ? source.length : at);
    if (c === '/' && source[i + 1] === '/') i = end(source.indexOf('\n', i));
    else if (c === '/' && source[i + 1] === '*') i = end(source.indexOf('*/', i + 2)) + 1;
    else if (c === '"' || c === "'" || c === '`') {
      let j = i + 1;
      while (j < source.length && source[j] !== c && !(c !== '`' && source[j] === '\n')) j += source[j] === '\\' ? 2 : 1;
      found.push([i + 1, source.slice(i + 1, j)]);
      i = j;
    }
  }
  return found;
}

/** The GLSL-bearing regions of a file, as [offset, text]. */
function regions(file, text) {
  if (/\.html$/.test(file)) return findShaderTags(text).map((tag) => [tag.start, tag.text]);
  if (/\.(js|mjs)$/.test(file)) return stringLiterals(text);
  if (/\.(glsl|vert|frag)$/.test(file)) return [[0, text]];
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
    const lineAt = (offset) => text.slice(0, offset).split('\n').length;
    text.split('\n').forEach((l, i) => {
      if (MARKER.pattern.test(l)) found.push({ file, line: i + 1, what: MARKER.what, text: l.trim() });
    });
    for (const [offset, region] of regions(file, text)) {
      for (const m of region.matchAll(/[^;{}]+/g)) {
        const statement = m[0];
        for (const { what, test } of LEAK_RULES) {
          if (!test(statement)) continue;
          const lead = statement.length - statement.trimStart().length;
          found.push({ file, line: lineAt(offset + m.index + lead), what, text: statement.trim().split('\n')[0] });
        }
      }
    }
  }
  return found;
}

/** Throws, naming file and line of each, when `files` would leak an answer. */
export function refuseLeaks(files) {
  const leaks = findLeaks(files);
  if (leaks.length === 0) return;
  const list = leaks.map((l) => `  ${l.file}:${l.line}: ${l.what}: ${l.text.slice(0, 100)}`).join('\n');
  throw new Error(
    `leaks: the kit would ship ${leaks.length} answer${leaks.length === 1 ? '' : 's'}; ` +
      `remove them from those files (or keep that code out of the shipped folders):\n${list}`,
  );
}
