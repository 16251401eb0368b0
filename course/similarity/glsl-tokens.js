// A small GLSL ES tokenizer for comparing hand-ins: comments and whitespace dropped, numbers in
// one spelling, and every name a student chose replaced by one placeholder, so a copy that was
// renamed, re-indented and re-commented reads the same as its original. Names GLSL itself
// defines are kept: they are the code's structure, not its author's taste. The built-in
// functions and variables are the project's GLSL parser's own tables (@shaderfrog/glsl-parser,
// the names it knows without a declaration); the keywords and types are GLSL ES 1.00 and 3.00,
// section 3.6 of the specifications. Used by the similarity comparison.
//
// A tokenizer, not the parser's tree: a hand-in is compared as it was handed in, and one that
// does not compile (a missing ';', a half-written TODO) is as much a copy as one that does; the
// parser refuses such a text outright (the GLSL readers' unit tests show it).

import { BUILT_INS, FN_BUILT_INS } from '@shaderfrog/glsl-parser/parser/grammar.js';

const KEYWORDS = `attribute const uniform varying in out inout centroid flat smooth layout invariant
break continue do for while if else switch case default return discard struct precision highp mediump lowp
void bool int uint float vec2 vec3 vec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4
mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
sampler2D samplerCube sampler3D sampler2DShadow true false`;
// GLSL ES 1.00's explicit-lod lookups (section 8.7), which the parser's desktop table lacks.
const ES_LOOKUPS = 'texture2DLod textureCubeLod';
const KNOWN = new Set([...`${KEYWORDS} ${ES_LOOKUPS}`.split(/\s+/), ...FN_BUILT_INS, ...BUILT_INS.vertex, ...BUILT_INS.fragment]);

const OPERATORS = [
  '<<=',
  '>>=',
  '++',
  '--',
  '&&',
  '||',
  '^^',
  '==',
  '!=',
  '<=',
  '>=',
  '+=',
  '-=',
  '*=',
  '/=',
  '%=',
  '&=',
  '|=',
  '^=',
  '<<',
  '>>',
];
const NUMBER = /^(?:0[xX][0-9a-fA-F]+|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)[fFuU]?/;
const NAME = /^[A-Za-z_]\w*/;

/** A number's value in one spelling: 1.0, 1., 1.00 and 1e0 are all "1". */
export function canonicalNumber(text) {
  const body = text.replace(/[fFuU]$/, '');
  const value = /^0[xX]/.test(body) ? parseInt(body, 16) : Number(body);
  return Number.isFinite(value) ? String(value) : body;
}

/**
 * Tokens of a GLSL source: [{ kind: 'name' | 'known' | 'number' | 'op' | 'directive', text, norm,
 * line, start }] with `norm` the compared form ('$' for a student's name), `line` 1-based and
 * `start` the token's offset in the source. With `comments`, each comment is a token too (kind
 * 'comment', its text without the markers, spacing collapsed), for what a student wrote in them.
 */
export function tokenize(source, { comments = false } = {}) {
  const tokens = [];
  let line = 1;
  let i = 0;
  const text = String(source);
  while (i < text.length) {
    const c = text[i];
    if (c === '\n') {
      line++;
      i++;
      continue;
    }
    if (/\s/.test(c)) {
      i++;
      continue;
    }
    if (text.startsWith('//', i) || text.startsWith('/*', i)) {
      const block = text[i + 1] === '*';
      const end = block ? text.indexOf('*/', i + 2) : text.indexOf('\n', i);
      const stop = end < 0 ? text.length : block ? end + 2 : end;
      const body = text
        .slice(i + 2, block && end >= 0 ? end : stop)
        .replace(/\s+/g, ' ')
        .trim();
      if (comments && body) tokens.push({ kind: 'comment', text: body, norm: body, line, start: i });
      line += (text.slice(i, stop).match(/\n/g) ?? []).length;
      i = stop;
      continue;
    }
    // A preprocessor line (#define NUM_LIGHTS ...) is one token, whitespace collapsed.
    if (c === '#' && /(^|\n)[ \t]*$/.test(text.slice(0, i))) {
      let end = text.indexOf('\n', i);
      if (end < 0) end = text.length;
      const directive = text
        .slice(i, end)
        .replace(/\/\/.*$/, '')
        .replace(/\s+/g, ' ')
        .trim();
      tokens.push({ kind: 'directive', text: directive, norm: directive, line, start: i });
      i = end;
      continue;
    }
    const rest = text.slice(i, i + 64);
    const number = /^\.?\d/.test(rest) ? NUMBER.exec(rest) : null;
    if (number) {
      tokens.push({ kind: 'number', text: number[0], norm: canonicalNumber(number[0]), line, start: i });
      i += number[0].length;
      continue;
    }
    const name = NAME.exec(rest);
    if (name) {
      let word = name[0];
      let end = i + word.length;
      while (end < text.length && /\w/.test(text[end])) end++; // names longer than the window
      word = text.slice(i, end);
      const known = KNOWN.has(word);
      tokens.push({ kind: known ? 'known' : 'name', text: word, norm: known ? word : '$', line, start: i });
      i = end;
      continue;
    }
    const op = OPERATORS.find((o) => text.startsWith(o, i)) ?? c;
    tokens.push({ kind: 'op', text: op, norm: op, line, start: i });
    i += op.length;
  }
  return tokens;
}

/**
 * The source cut into statements at ";", "{" and "}" (the cut token included), each as
 * { norm: its tokens' compared forms joined, first, last (lines), start, end (offsets in the
 * source, so the statement can be shown as the student wrote it), tokens }; empty ones dropped.
 */
export function statements(source) {
  const out = [];
  let current = [];
  const flush = () => {
    if (current.length) {
      const end = current.at(-1).start + current.at(-1).text.length;
      out.push({
        norm: current.map((t) => t.norm).join(' '),
        first: current[0].line,
        last: current.at(-1).line,
        start: current[0].start,
        end,
        tokens: current,
      });
    }
    current = [];
  };
  for (const token of tokenize(source)) {
    current.push(token);
    if (token.kind === 'directive' || token.text === ';' || token.text === '{' || token.text === '}') flush();
  }
  flush();
  return out;
}
