import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseParams, formatParams, uniformValue } from '../../js/params.js';
import { KEYS } from '../../js/keys.js';
import { translator, pickLanguage } from '../../js/i18n.js';

const PARSE_CASES = [
  ['', {}, { mesh: 'sphere', exposure: 14, axes: true, camera: [0, 0, 5], size: null }],
  ['?exposure=12&axes=0&camera=1,2,3', {}, { exposure: 12, axes: false, camera: [1, 2, 3] }],
  ['?size=512x256&ui=0', {}, { size: [512, 256], ui: false }],
  ['?exposure=99', {}, { exposure: 18 }], // clamped to the slider
  ['?roughness=-20', {}, { roughness: -16 }],
  ['', { texture: 'data/textures/earthmap1k.jpg' }, { texture: 'data/textures/earthmap1k.jpg' }],
  ['?texture=none', { texture: 'data/textures/earthmap1k.jpg' }, { texture: 'none' }],
];

for (const [search, defaults, expected] of PARSE_CASES) {
  test(`parseParams('${search}')`, () => {
    const { state, problems } = parseParams(search, defaults);
    assert.deepEqual(problems, []);
    for (const [key, value] of Object.entries(expected)) assert.deepEqual(state[key], value, key);
  });
}

const BAD_CASES = [
  ['?colour=red', /unknown parameter 'colour'/],
  ['?exposure=bright', /exposure must be a number/],
  ['?camera=1,2', /camera must be 3 numbers/],
  ['?size=big', /size must be WIDTHxHEIGHT/],
];
for (const [search, message] of BAD_CASES) {
  test(`parseParams('${search}') reports the problem and keeps the default`, () => {
    const { state, problems } = parseParams(search);
    assert.equal(problems.length, 1);
    assert.match(problems[0], message);
    const key = new URLSearchParams(search).keys().next().value;
    if (KEYS[key]) assert.deepEqual(state[key], KEYS[key].default);
  });
}

test('formatParams writes only what differs from the page defaults, and round-trips', () => {
  const defaults = { texture: 'data/textures/earthmap1k.jpg' };
  const { state } = parseParams('?exposure=12.5&camera=1,2,3&wireframe=1', defaults);
  const query = formatParams(state, defaults);
  assert.equal(query, 'wireframe=1&exposure=12.5&camera=1%2C2%2C3');
  assert.deepEqual(parseParams(`?${query}`, defaults).state, state);
});

test('log2 sliders give 2^value to the shader; linear ones their value', () => {
  assert.equal(uniformValue('exposure', 14), 16384);
  assert.equal(uniformValue('roughness', -16), 2 ** -16);
  assert.equal(uniformValue('bumpiness', 0), 1);
  assert.equal(uniformValue('normalLength', 0.3), 0.3);
});

test('every English string has a Spanish one, and lang= wins over the browser', () => {
  const en = translator('en');
  const es = translator('es');
  for (const key of ['badObj', 'loadObj', 'notAnOption', 'noWebGL']) assert.notEqual(es(key), en(key), key);
  assert.equal(pickLanguage('es', ['en-US']), 'es');
  assert.equal(pickLanguage('', ['es-ES', 'en']), 'es');
  assert.equal(pickLanguage('', ['de-DE']), 'en');
  assert.equal(en('badObj', { file: 'a.obj', reason: 'x' }), 'Could not load mesh a.obj: x. The previous mesh is kept.');
});
