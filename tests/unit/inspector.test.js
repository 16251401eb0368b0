// The inspector's pure parts (js/inspector/) on the lessons' own fragment shaders, parsed by
// @shaderfrog/glsl-parser: the variables listed by scope with the statements that set them, the
// instrumented copy (the capture after the chosen statement, guarded by the loop index), and how
// a value is coloured.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import * as parser from '@shaderfrog/glsl-parser';
import { analyse, instrument } from '../../js/inspector/instrument.js';
import { describeVariables } from '../../js/inspector/variables.js';
import { showOf, scaleOf, valueOf, vectorOf } from '../../js/inspector/choice.js';
import { KEYS } from '../../js/keys.js';
import { SHOWS, MARK } from '../../js/inspector/glsl.js';
import { shaderSources } from '../../lesson/shader-tags.js';

const shaderOf = (page, stage) => shaderSources(fs.readFileSync(new URL(`../../${page}.html`, import.meta.url), 'utf8'))[`${stage}Shader`];
const fragmentOf = (page) => shaderOf(page, 'fragment');

// page -> variables that must be listed, with [kind, number of statements that set them]
const LISTED = {
  simpleTexture: { vUv: ['varying', 1] },
  phong: {
    'main.I': ['local', 3],
    'main.n': ['local', 1],
    'for.i': ['loop index', 1],
    'for.l': ['local', 1],
    'for.nDotH': ['local', 1],
    'to_sRGB.linear': ['parameter', 1],
    exposure: ['uniform', 1],
    vNormal: ['varying', 1],
  },
  envMapping: { 'main.color': ['local', 2], 'main.r': ['local', 1] },
  normalMapping: { 'main.nTangent': ['local', 3], 'main.N': ['local', 1], 'for.h': ['local', 1], 'main.tangentToView': ['local', 1] },
};
// page -> its vertex shader's variables, with [kind, number of statements that set them]
const VERTEX_LISTED = {
  simpleTexture: { 'vertex:vUv': ['output', 1] },
  phong: { 'vertex:vNormal': ['output', 1], 'vertex:main.viewPosition': ['local', 1] },
  normalMapping: { 'vertex:tangent': ['attribute', 1], 'vertex:vTangent': ['output', 1], 'vertex:vBitangent': ['output', 1] },
};
test('a statement is labelled by its own text, without the comments and blank lines after it', () => {
  const source = 'void main() {\n  float a = 1.0;\n  // TODO: more\n  /* a note */\n\n  a += 2.0; // why\n  gl_FragColor = vec4(a);\n}\n';
  const [a] = describeVariables(analyse(parser, source).variables).filter((v) => v.id === 'main.a');
  assert.deepEqual(
    a.points.map((p) => p.text),
    ['float a = 1.0;', 'a += 2.0;'],
  );
});

for (const [page, expected] of Object.entries(LISTED)) {
  test(`${page}: the student's variables by scope, with the statements that set them`, () => {
    const list = describeVariables(analyse(parser, fragmentOf(page)).variables);
    for (const [id, [kind, points]] of Object.entries(expected)) {
      const v = list.find((x) => x.id === id);
      assert.ok(v, `${id} not listed (listed: ${list.map((x) => x.id).join(', ')})`);
      assert.deepEqual([v.kind, v.points.length], [kind, points], id);
    }
    assert.ok(!list.some((v) => /sampler/.test(v.type)), 'samplers have no colour');
    assert.ok(list.every((v) => v.stage === 'fragment' && v.columns === (/^mat/.test(v.type) ? Number(v.type[3]) : 0)));
  });
}

for (const [page, expected] of Object.entries(VERTEX_LISTED)) {
  test(`${page}: the vertex shader's locals, attributes and outputs, outputs only after the statements that write them`, () => {
    const list = describeVariables(analyse(parser, shaderOf(page, 'vertex'), 'vertex').variables);
    for (const [id, [kind, points]] of Object.entries(expected)) {
      const v = list.find((x) => x.id === id);
      assert.ok(v, `${id} not listed (listed: ${list.map((x) => x.id).join(', ')})`);
      assert.deepEqual([v.kind, v.points.length, v.stage], [kind, points, 'vertex'], id);
      assert.equal(
        v.points.some((p) => p.entry),
        kind !== 'output' && kind !== 'local',
        id,
      );
    }
  });
}

test('matrices of every shape are listed with their columns, and shown by column or times a vector', () => {
  const source =
    'uniform mat4 m4;\nvoid main() {\n  mat2x3 a = mat2x3(1.0);\n  mat3 b = mat3(2.0);\n  gl_FragColor = vec4(a * vec2(1.0), b[0].x) + m4[0];\n}\n';
  const list = describeVariables(analyse(parser, source).variables);
  assert.deepEqual(
    list.map((v) => [v.id, v.type, v.size, v.columns]),
    [
      ['m4', 'mat4', 4, 4],
      ['main.a', 'mat2x3', 3, 2],
      ['main.b', 'mat3', 3, 3],
    ],
  );
  const { source: copy } = instrument(parser, source, { variable: 'main.a' });
  assert.match(copy, /mat2x3 a = mat2x3\(1\.0\);\s*labInspectValue = labInspectMatrix\(a\);/);
  assert.match(
    copy,
    /vec4 labInspectMatrix\(mat2x3 m\) \{\s*if \(labInspectColumn == 0\) return vec4\(m\[0\], 0\.0\);\s*if \(labInspectColumn == 1\) return vec4\(m\[1\], 0\.0\);\s*return vec4\(m \* labInspectVector\.xy, 0\.0\);\s*\}/,
  );
  assert.match(instrument(parser, source, { variable: 'm4' }).source, /return vec4\(m \* labInspectVector\);/);
});

test('normalMapping: a vertex shader variable is captured in a copy of the vertex shader and carried to the picture by a varying', () => {
  const sources = { vertex: shaderOf('normalMapping', 'vertex'), fragment: fragmentOf('normalMapping') };
  const made = instrument(parser, sources, { variable: 'vertex:vTangent' });
  assert.equal(made.variable.stage, 'vertex');
  assert.match(made.vertex, /varying vec4 labInspectCarried;\s*varying float labInspectCarriedHit;/);
  assert.match(made.vertex, /void main\(\) \{\s*labInspectCarried = vec4\(0\.0\); labInspectCarriedHit = 0\.0;/);
  assert.match(
    made.vertex,
    /vTangent = mat3\(modelViewMatrix\) \* tangent;\s*labInspectCarried = vec4\(vTangent, 0\.0\); labInspectCarriedHit = 1\.0;/,
  );
  assert.match(made.source, /labInspectValue = labInspectCarried;\s*labInspectHit = labInspectCarriedHit > 0\.9999;/);
  // A name the fragment shader also has is the fragment shader's; the prefix names the vertex's.
  assert.equal(instrument(parser, sources, { variable: 'vTangent' }).vertex, null);
  assert.equal(instrument(parser, sources, { variable: 'viewPosition' }).variable.id, 'vertex:main.viewPosition');
  // The fragment-only form (a string) never reads a vertex shader.
  assert.throws(
    () => instrument(parser, sources.fragment, { variable: 'vertex:vTangent' }),
    /the fragment shader has no variable 'vertex:vTangent'/,
  );
});

test('every return of main writes the captured value first, in a block, a bare if, an else and a loop', () => {
  const source = [
    'void main() {',
    '  float a = 1.0;',
    '  if (a > 2.0) return;',
    '  else if (a > 1.5) { gl_FragColor = vec4(0.0); return; }',
    '  else return;',
    '  for (int i = 0; i < 2; i++) return;',
    '  gl_FragColor = vec4(a);',
    '}',
    'float f() { return 1.0; }',
    '',
  ].join('\n');
  const { source: copy } = instrument(parser, source, { variable: 'main.a' });
  const output = 'gl_FragColor = labInspectOutput(labInspectValue, labInspectHit);';
  const main = copy.slice(copy.indexOf('void main'), copy.indexOf('float f()'));
  // Four returns and the end of main.
  assert.equal(main.split(output).length - 1, 5, main);
  assert.equal(main.split('return;').length - 1, 4);
  for (const text of main.split('return;').slice(0, -1))
    assert.ok(text.trimEnd().endsWith(output), `a return without the output before it: ${text}`);
  assert.match(copy, /float f\(\) \{ return 1\.0; \}/);
});

test("the lessons' fragment shaders round-trip byte for byte through the parser", () => {
  for (const page of Object.keys(LISTED))
    assert.equal(parser.generate(parser.parse(fragmentOf(page), { quiet: true })), fragmentOf(page), page);
});

const CAPTURES = [
  // [choice, what the copy holds right after the chosen statement]
  [{ variable: 'I', at: 3, iteration: 1 }, /I \+= [^;]*;\s*if \(i == 1\) \{ labInspectValue = vec4\(I, 0\.0\); labInspectHit = true; \}/],
  [{ variable: 'I', at: 2 }, /I = vec3\(0\.0\);\s*labInspectValue = vec4\(I, 0\.0\); labInspectHit = true;\s*for/],
  [
    { variable: 'main.m' },
    /float m = 1\.0 \/ roughness;(\s|\/\/[^\n]*)*labInspectValue = vec4\(m, 0\.0, 0\.0, 0\.0\); labInspectHit = true;\s*float normalLength2/,
  ],
  [{ variable: 'lightColors', iteration: 1 }, /void main\(\) \{[\s\S]*labInspectValue = vec4\(lightColors\[1\], 0\.0\);/],
  [
    { variable: 'for.i', iteration: 0 },
    /for \(int i = 0; i < NUM_LIGHTS; i\+\+\) \{\s*if \(i == 0\) \{ labInspectValue = vec4\(float\(i\), 0\.0, 0\.0, 0\.0\);/,
  ],
];
for (const [choice, expected] of CAPTURES) {
  test(`phong: the copy for ${JSON.stringify(choice)} captures after the chosen statement and writes it last`, () => {
    const source = fragmentOf('phong');
    const { source: copy } = instrument(parser, source, choice);
    assert.match(copy, expected);
    assert.match(copy, /gl_FragColor = labInspectOutput\(labInspectValue, labInspectHit\);\s*\}\s*$/);
    assert.ok(copy.includes(MARK) && !source.includes(MARK));
    // The student's text is all there, in order: the copy only adds.
    const kept = source.split('\n').filter((l) => l.trim());
    let at = 0;
    for (const line of kept) at = copy.indexOf(line.trim(), at) + 1 || assert.fail(`line lost: ${line}`);
  });
}

const REFUSED = [
  [{ variable: 'nothing' }, /^Error: inspector: the fragment shader has no variable 'nothing' to show; choose one of /],
  [{ variable: 'x' }, /^Error: inspector: could not read the fragment shader \(line 1\)/, 'void main() { float x = ; }'],
];
for (const [choice, message, source] of REFUSED) {
  test(`instrument refuses ${JSON.stringify(choice)} naming the module and what to do`, () => {
    assert.throws(() => instrument(parser, source ?? fragmentOf('phong'), choice), message);
  });
}

const SHOWN = [
  [{ base: 'float', size: 1 }, 'auto', { show: SHOWS.scale, pick: 0 }],
  [{ base: 'bool', size: 1 }, 'auto', { show: SHOWS.bool, pick: 0 }],
  [{ base: 'float', size: 3 }, 'auto', { show: SHOWS.encoded, pick: 0 }],
  [{ base: 'float', size: 3 }, 'raw', { show: SHOWS.raw, pick: 0 }],
  [{ base: 'float', size: 3 }, 'length', { show: SHOWS.scale, pick: 4 }],
  [{ base: 'float', size: 2 }, 'y', { show: SHOWS.scale, pick: 1 }],
];
for (const [variable, as, expected] of SHOWN) {
  test(`a ${variable.base}${variable.size} shown as ${as}`, () =>
    assert.deepEqual(showOf({ ...variable, name: 'v', type: 't' }, as), expected));
}

test('a component the variable does not have is an error; the scale and the probed value', () => {
  assert.throws(() => showOf({ base: 'float', size: 3, name: 'n', type: 'vec3' }, 'w'), /^Error: inspector: n is a vec3, it has no \.w/);
  assert.equal(scaleOf('auto', { min: -0.25, max: 0.5 }), 0.5);
  assert.equal(scaleOf('auto', { min: null, max: null }), 1);
  assert.equal(scaleOf('2', { min: -9, max: 9 }), 2);
  assert.deepEqual(valueOf({ base: 'float', size: 3 }, [1, 2, 3, 0]), [1, 2, 3]);
  assert.equal(valueOf({ base: 'bool', size: 1 }, [1, 0, 0, 0]), true);
  assert.equal(valueOf({ base: 'int', size: 1 }, [2.0000002, 0, 0, 0]), 2);
});

test("errorText: an inspector error in the page's language, a shader line as the HTML file's", async () => {
  const { inspectorError, errorData, errorText } = await import('../../js/inspector/errors.js');
  const { translator } = await import('../../js/i18n.js');
  const error = inspectorError('unreadable', { line: 3, message: 'x' }, 'inspector: could not read');
  const info = { data: errorData(error), text: error.message };
  assert.equal(
    errorText(info, translator('es'), (stage, line) => line + 40),
    'El inspector no ha podido leer el fragment shader (línea 43): x. Corrige el shader (Recargar) o no elijas ninguna variable.',
  );
  assert.match(
    errorText({ data: errorData(inspectorError('unreadable', { message: 'x' }, '')), text: '' }, translator('en')),
    /^The inspector could not read the fragment shader: x/,
  );
  assert.equal(errorText({ data: null, text: 'as it is' }, translator('es')), 'as it is');
  const vertex = inspectorError('unreadable', { stage: 'vertex', line: 2, message: 'y' }, '');
  assert.match(
    errorText({ data: errorData(vertex), text: '' }, translator('en'), (stage, line) => (stage === 'vertex' ? line + 10 : line)),
    /the vertex shader \(line 12\): y/,
  );
});

test('the vector a matrix is applied to: one to four numbers, the missing ones 0', () => {
  assert.deepEqual(vectorOf('0,0,1'), [0, 0, 1, 0]);
  assert.deepEqual(vectorOf(' 1, -2.5e-1 ,3,4'), [1, -0.25, 3, 4]);
  assert.deepEqual(vectorOf('2'), [2, 0, 0, 0]);
  const { check } = KEYS.inspectVector;
  for (const ok of ['0,0,1', '1', '1,2,3,4', ' -1.5 , 2e3 ']) assert.ok(check(ok), ok);
  for (const bad of ['', '1,,2', 'a,b', '1,2,3,4,5', '0,0,Infinity']) assert.ok(!check(bad), bad);
});
