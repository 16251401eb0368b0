import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { findHabits, explainErrors, hintText, errorHints, withHint } from '../../js/glsl-habits.js';
import { parseInfoLog } from '../../js/shader-errors.js';
import { strings, LANGUAGES } from '../../js/i18n.js';
import { PAGES } from '../../lesson/pages.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { HABIT_CASES } from '../fixtures/glsl-habits.js';

for (const { name, shaders, hint } of HABIT_CASES) {
  test(`findHabits: ${name}`, () => {
    const found = findHabits(shaders[hint.stage], hint.stage).map(({ id, name: n, line }) => ({ id, name: n, line }));
    assert.deepEqual(found, [{ id: hint.id, name: hint.name, line: hint.line }]);
    const other = hint.stage === 'vertex' ? 'fragment' : 'vertex';
    assert.deepEqual(findHabits(shaders[other], other), []);
  });
}

test('explainErrors: the habit goes to the first error at its line, once', () => {
  const { shaders } = HABIT_CASES.find((c) => c.hint.name === 'sample');
  // ANGLE's two lines for a reserved word, and an unrelated error further down.
  const entries = [{ shaderLine: 5 }, { shaderLine: 5 }, { shaderLine: 6 }];
  assert.deepEqual(explainErrors(entries, shaders.fragment, 'fragment'), [{ id: 'reservedWord', name: 'sample', use: '' }, null, null]);
});

test('explainErrors: a refused habit at no error line goes to the first error; one that compiles never does', () => {
  const { shaders } = HABIT_CASES.find((c) => c.hint.id === 'fragData');
  assert.deepEqual(explainErrors([{ shaderLine: null }], shaders.fragment, 'fragment'), [{ id: 'fragData', name: '', use: '' }]);
  const lowered = HABIT_CASES.find((c) => c.hint.id === 'precisionLowered').shaders.fragment;
  assert.deepEqual(explainErrors([{ shaderLine: 1 }], lowered, 'fragment'), [null]);
  assert.deepEqual(explainErrors([], shaders.fragment, 'fragment'), []);
});

test('a habit in a comment is no habit', () => {
  assert.deepEqual(findHabits('// mat3 transpose(mat3 m);\n/* vec4 sample = x; */\nvoid main() {}', 'fragment'), []);
});

test("the lessons' own shaders have no habit", () => {
  for (const page of PAGES) {
    const { vertexShader, fragmentShader } = shaderSources(fs.readFileSync(new URL(`../../${page}`, import.meta.url), 'utf8'));
    assert.deepEqual([...findHabits(vertexShader, 'vertex'), ...findHabits(fragmentShader, 'fragment')], [], page);
  }
});

test('every habit has its words in every language, naming what clashes and what to write', () => {
  for (const { hint } of HABIT_CASES) {
    for (const lang of LANGUAGES) {
      const text = hintText(hint, lang, hint.stage);
      assert.ok(strings(lang)[`hint_${hint.id}`], `${lang}: hint_${hint.id}`);
      assert.doesNotMatch(text, /\{\w+\}/, text);
      if (hint.name) assert.ok(text.includes(hint.name), `${lang} ${hint.id}: ${text}`);
      if (hint.use) assert.ok(text.includes(hint.use), `${lang} ${hint.id}: ${text}`);
    }
  }
  assert.notEqual(hintText(HABIT_CASES[0].hint, 'es'), hintText(HABIT_CASES[0].hint, 'en'));
});

test('errorHints and withHint: each hint once, under the error it explains', () => {
  const hint = { id: 'builtinFunction', name: 'transpose', use: '' };
  const errors = [
    { stage: 'fragment', line: 70, message: 'a', hint },
    { stage: 'fragment', line: 70, message: 'b', hint },
    { stage: 'fragment', line: 71, message: 'c', hint: null },
  ];
  assert.deepEqual(errorHints(errors, 'en'), [hintText(hint, 'en')]);
  assert.equal(withHint('x', errors[0], 'es'), `x\n→ ${hintText(hint, 'es')}`);
  assert.equal(withHint('x', errors[2], 'es'), 'x');
  assert.deepEqual(errorHints(undefined, 'en'), []);
});

test("parseInfoLog: a message quoting a line break (ANGLE's refused #extension) stays one entry", () => {
  const log =
    "ERROR: 0:64: '\n' : extension directive must occur before any non-preprocessor tokens in ESSL3\nERROR: 0:70: 'x' : syntax error\n";
  assert.deepEqual(parseInfoLog(log), [
    { severity: 'error', line: 64, message: "'\\n' : extension directive must occur before any non-preprocessor tokens in ESSL3" },
    { severity: 'error', line: 70, message: "'x' : syntax error" },
  ]);
});
