// A GLSL ES 3.00 tokenizer for the shader rewrites of research/page/fp16-emulation.js: comments
// dropped, preprocessor lines kept whole, each token with the line it is on (for errors).
// Lexical rules: GLSL ES 3.00 specification, section 3 (3.4 preprocessor, 3.6 keywords,
// 3.8 operators, 4.1.4 and 4.1.5 integer and float literals). Pure, no DOM.

// Basic types (section 4.1) that can start a declaration or a constructor call.
export const TYPES = new Set(
  `void bool int uint float vec2 vec3 vec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4
mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 sampler2D sampler3D samplerCube
sampler2DShadow samplerCubeShadow sampler2DArray sampler2DArrayShadow isampler2D isampler3D isamplerCube
isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray`.split(/\s+/),
);

// Longest first, so '<<=' is not read as '<' '<' '='.
const OPERATORS = [
  '<<=',
  '>>=',
  '++',
  '--',
  '<=',
  '>=',
  '==',
  '!=',
  '&&',
  '||',
  '^^',
  '+=',
  '-=',
  '*=',
  '/=',
  '%=',
  '&=',
  '^=',
  '|=',
  '<<',
  '>>',
  ...'+-*/%<>=!~&|^?:;,.()[]{}',
];
const NUMBER = /^(?:0[xX][0-9a-fA-F]+[uU]?|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?[fFuU]?)/;
const IDENTIFIER = /^[A-Za-z_]\w*/;

/** Tokens of a shader: { type: 'pp' | 'id' | 'number' | 'op', text, line }. */
export function tokenize(source) {
  const tokens = [];
  let line = 1;
  let atLineStart = true;
  let rest = source;
  while (rest.length) {
    const ws = /^[ \t\r\f\v]+/.exec(rest);
    if (ws) {
      rest = rest.slice(ws[0].length);
      continue;
    }
    if (rest[0] === '\n') {
      line++;
      atLineStart = true;
      rest = rest.slice(1);
      continue;
    }
    if (rest.startsWith('//')) {
      const end = rest.indexOf('\n');
      rest = end < 0 ? '' : rest.slice(end);
      continue;
    }
    if (rest.startsWith('/*')) {
      const end = rest.indexOf('*/', 2);
      if (end < 0) throw new Error(`glsl-tokens: line ${line}: unterminated /* comment`);
      line += rest.slice(0, end).split('\n').length - 1;
      rest = rest.slice(end + 2);
      continue;
    }
    if (atLineStart && rest[0] === '#') {
      // A directive runs to the end of the line, backslash continuations included.
      const m = /^#(?:[^\n\\]|\\\r?\n|\\)*/.exec(rest);
      const text = m[0]
        .replace(/\\\r?\n/g, ' ')
        .replace(/\/\/.*$/, '')
        .trimEnd();
      tokens.push({ type: 'pp', text, line });
      line += m[0].split('\n').length - 1;
      rest = rest.slice(m[0].length);
      continue;
    }
    atLineStart = false;
    const number = NUMBER.exec(rest);
    if (number) {
      tokens.push({ type: 'number', text: number[0], line });
      rest = rest.slice(number[0].length);
      continue;
    }
    const id = IDENTIFIER.exec(rest);
    if (id) {
      tokens.push({ type: 'id', text: id[0], line });
      rest = rest.slice(id[0].length);
      continue;
    }
    const op = OPERATORS.find((o) => rest.startsWith(o));
    if (!op) throw new Error(`glsl-tokens: line ${line}: unexpected character '${rest[0]}'`);
    tokens.push({ type: 'op', text: op, line });
    rest = rest.slice(op.length);
  }
  return tokens;
}
