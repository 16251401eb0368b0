// The fp16 rounding rewrite (rewriteRounding) over @shaderfrog/glsl-parser's tree: each
// construct the lessons use re-emitted as the expected texts below spell it, the texts the
// variant images were made from, so the variant images stay the same; what it
// does not rewrite, and a shader the parser cannot read, said with the module and the line.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { rewriteRounding } from '../../research/page/glsl-rewrite.js';
import { emulateFp16, FP16_PRELUDE } from '../../research/page/fp16-emulation.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { PAGES } from '../../lesson/pages.js';

// Rounding and literals made visible: R(...) is a rounding, L... a literal the hook saw.
const HOOKS = { name: 'rewrite-test', round: (c) => `R(${c})`, literal: (t) => `L${t}`, calls: new Set(['sin', 'dot', 'texture']) };

const CASES = [
  [
    'operators, calls in hooks.calls and uniform reads are rounded',
    'uniform float a; void main() { float b = a * 2.0 + sin(a); }',
    'uniform float a;\nvoid main() {\nfloat b = R(R(R(a) * L2.0) + R(sin(R(a))));\n}\n',
  ],
  [
    'ES 3.00 in/out: an `in` is read rounded, a sampler is not',
    'in vec2 uv; out vec4 color; uniform sampler2D t; void main() { color = texture(t, uv); }',
    'in vec2 uv;\nout vec4 color;\nuniform sampler2D t;\nvoid main() {\ncolor = R(texture(t, R(uv)));\n}\n',
  ],
  [
    'an array element read is rounded; a compound assignment rounds its operation',
    'uniform vec3 c[4]; void main() { vec3 s = vec3(0.0); for (int i = 0; i < 4; i++) s += c[i]; }',
    'uniform vec3 c[4];\nvoid main() {\nvec3 s = vec3(L0.0);\nfor (int i = 0; i < 4; i++) s = R(s + (R(c[i])));\n}\n',
  ],
  [
    'constant expressions stay constant; a local float const loses const',
    'const float K = 2.0 * 3.0; void main() { const float k = 1.5 + 1.0; const int n = 2 + 1; float x[n]; x[0] = k; }',
    'const float K = L2.0 * L3.0;\nvoid main() {\nfloat k = R(L1.5 + L1.0);\nconst int n = 2 + 1;\nfloat x[n];\nx[0] = k;\n}\n',
  ],
  [
    'increments, ternaries, unary operators, booleans',
    'void main() { float x = 1.0; x++; --x; x *= 2.0; x = x > 1.0 ? x - 1.0 : -x; bool b = !(x < 0.5) && true; }',
    'void main() {\nfloat x = L1.0;\nx++;\n--x;\nx = R(x * (L2.0));\nx = x > L1.0 ? R(x - L1.0) : -x;\nbool b = !(x < L0.5) && true;\n}\n',
  ],
  [
    'prototypes, parameters with qualifiers, user calls',
    'float f(float a, inout float b); float f(float a, inout float b) { b = a / 2.0; return b; } void main() { float q; f(1.0, q); }',
    'float f(float a , inout float b);\nfloat f(float a , inout float b) {\nb = R(a / L2.0);\nreturn b;\n}\nvoid main() {\nfloat q;\nf(L1.0, q);\n}\n',
  ],
  [
    'while, do, if/else, discard, return',
    'void main() { int i = 0; while (i < 3) { i++; } do { i--; } while (i > 0); if (i == 0) discard; else { return; } }',
    'void main() {\nint i = 0;\nwhile (i < 3) {\ni++;\n}\ndo {\ni--;\n} while (i > 0);\nif (i == 0) discard; else {\nreturn;\n}\n}\n',
  ],
  [
    'swizzles, literal spellings (hex, exponent, 1., .5, 3u)',
    'void main() { vec4 v = vec4(1.0); v.xy = v.zw * 0.5e1; float h = 0x1F == 31 ? 1. : .5; uint u = 3u; }',
    'void main() {\nvec4 v = vec4(L1.0);\nv.xy = R(v.zw * L0.5e1);\nfloat h = 0x1F == 31 ? L1. : L.5;\nuint u = 3u;\n}\n',
  ],
  [
    'preprocessor lines are kept as written, on lines of their own',
    '#define N 2\nuniform vec2 p;\nvoid main() {\n#if N > 1\nfloat x = p.x;\n#endif\n}',
    '#define N 2\nuniform vec2 p;\nvoid main() {\n\n#if N > 1\n\nfloat x = R(p).x;\n\n#endif\n\n}\n',
  ],
  [
    'several declarators, comma expressions, empty for clauses, continue, break',
    'void main() { float a, b = 1.0, c; a = b, c = a; for (;;) { break; } for (a = 0.0; a < 1.0; a += 0.25) continue; }',
    'void main() {\nfloat a, b = L1.0, c;\na = b, c = a;\nfor (; ; ) {\nbreak;\n}\nfor (a = L0.0; a < L1.0; a = R(a + (L0.25))) continue;\n}\n',
  ],
  // The two below the hand-written reader did not emit this way (it spaced `float ;`, and it could
  // not read an array type): the parser reads them, and the text is the same GLSL.
  [
    'a precision statement is kept as written',
    'precision highp float;\nvoid main() { ; }',
    'precision highp float;\nvoid main() {\n;\n}\n',
  ],
  [
    'matrices are read rounded; an array type and its constructor',
    'uniform mat3 m; varying vec3 n; void main() { vec3 r = m * n; float[2] e = float[2](1.0, 2.0); }',
    'uniform mat3 m;\nvarying vec3 n;\nvoid main() {\nvec3 r = R(R(m) * R(n));\nfloat[2] e = float[2](L1.0, L2.0);\n}\n',
  ],
  [
    'a struct declaration is kept; its field reads are rounded by the operations on them',
    'struct S { float a; };\nuniform S s;\nvoid main() { float x = s.a * 2.0; }',
    'struct S { float a; };\nuniform S s;\nvoid main() {\nfloat x = R(s.a * L2.0);\n}\n',
  ],
];

for (const [what, source, expected] of CASES) {
  test(`rewriteRounding: ${what}`, () => {
    assert.equal(rewriteRounding(source, HOOKS), expected);
  });
}

const FAILURES = [
  ['a syntax error, at its line', 'void main() {\n  gl_FragColor = vec4(1.0 +;\n}', /^rewrite-test: line 2: Expected .*; fix the shader/],
  [
    'a switch is not rewritten',
    'void main() {\n  switch (1) { case 1: break; }\n}',
    /^rewrite-test: line 2: a switch statement is not rewritten/,
  ],
  ['a method call is not rewritten', 'void main() {\n float x[2];\n int n = x.length(); }', /^rewrite-test: line 3: a method call/],
];

for (const [what, source, message] of FAILURES) {
  test(`rewriteRounding refuses ${what}`, () => {
    assert.throws(
      () => rewriteRounding(source, HOOKS),
      (error) => message.test(error.message),
    );
  });
}

test('emulateFp16 rewrites every lesson fragment shader, solution as shipped, behind the prelude', () => {
  for (const page of PAGES) {
    const fragment = shaderSources(fs.readFileSync(new URL(`../../${page}`, import.meta.url), 'utf8')).fragmentShader;
    const out = emulateFp16(fragment);
    assert.ok(out.startsWith(FP16_PRELUDE), page);
    assert.match(out.slice(FP16_PRELUDE.length), /fp16_round\(/, page);
    assert.doesNotMatch(out.slice(FP16_PRELUDE.length), /\/\/|\/\*/, `${page}: comments are dropped`);
  }
});
