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
import { showOf, scaleOf, valueOf } from '../../js/inspector/choice.js';
import { SHOWS, MARK } from '../../js/inspector/glsl.js';

const fragmentOf = (page) =>
  /<script type="x-shader\/x-fragment" id="fragmentShader"[^>]*>([\s\S]*?)<\/script>/.exec(
    fs.readFileSync(new URL(`../../${page}.html`, import.meta.url), 'utf8'),
  )[1];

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
  normalMapping: { 'main.nTangent': ['local', 3], 'main.N': ['local', 1], 'for.h': ['local', 1] },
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
    assert.ok(!list.some((v) => /sampler|mat/.test(v.type)), 'samplers and matrices have no colour');
  });
}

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
    errorText(info, translator('es'), (line) => line + 40),
    'El inspector no ha podido leer el fragment shader (línea 43): x. Corrige el shader (Recargar) o no elijas ninguna variable.',
  );
  assert.match(
    errorText({ data: errorData(inspectorError('unreadable', { message: 'x' }, '')), text: '' }, translator('en')),
    /^The inspector could not read the fragment shader: x/,
  );
  assert.equal(errorText({ data: null, text: 'as it is' }, translator('es')), 'as it is');
});
