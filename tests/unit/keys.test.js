// The table of state keys (js/keys.js) and the research plugin's rows (research/page/keys.js):
// every key carries how it applies (or says where it is read), every control a student sees is
// labelled in both languages, the uniforms the rows name are the contract's, and a plugin cannot
// declare a key twice or one that cannot apply.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { KEYS, FOLDERS } from '../../js/keys.js';
import { parseSize } from '../../lesson/url.js';
import { createSchema } from '../../js/params.js';
import * as apply from '../../js/apply.js';
import { uniformsOf, toUniform, setUniform, bindTexture, resizeArrays, showMesh } from '../../js/apply.js';
import { mergePlugin } from '../../research/page/extend.js';
import research from '../../research/page/plugin.js';
import { RESEARCH_KEYS, RESEARCH_FOLDERS } from '../../research/page/keys.js';

// The kinds of row: the functions js/apply.js exports that take (page, key, file), not its helpers.
const HELPERS = [uniformsOf, toUniform, showMesh];
const KINDS = new Set(Object.values(apply).filter((f) => typeof f === 'function' && !HELPERS.includes(f)));

/** Why a row cannot apply itself, or null: an apply function of a kind, or a place that reads it. */
function cannotApply(row) {
  if (row.readAt !== undefined) return ['start', 'frame'].includes(row.readAt) && !row.apply ? null : `readAt ${row.readAt} with apply`;
  if (typeof row.apply !== 'function') return `apply is ${JSON.stringify(row.apply)}, not a function`;
  return KINDS.has(row.apply) ? null : 'apply is not one of the kinds of js/apply.js';
}

test('every key of the shipped layer applies through a kind of js/apply.js, or is read at start or by the frame', () => {
  for (const [key, row] of Object.entries(KEYS)) assert.equal(cannotApply(row), null, key);
  assert.ok(KINDS.has(setUniform) && KINDS.has(bindTexture) && KINDS.size >= 10, [...KINDS].map((f) => f.name).join(', '));
});

const CANNOT = [
  ['no apply', { default: 0 }, /apply is undefined/],
  ['a name instead of a function', { apply: 'uniform' }, /apply is "uniform"/],
  ['a function of no kind', { apply: () => true }, /not one of the kinds/],
  ['read somewhere else', { readAt: 'later' }, /readAt later/],
];
for (const [name, row, why] of CANNOT) {
  test(`a row with ${name} cannot apply, and says so`, () => assert.match(cannotApply(row), why));
}

test('a row that sets a uniform names it, and only such rows do', () => {
  const setsUniform = new Set([setUniform, bindTexture, resizeArrays]);
  for (const [key, row] of Object.entries(KEYS)) {
    assert.equal(setsUniform.has(row.apply), uniformsOf(row).length > 0, key);
    assert.equal(row.apply === resizeArrays, Boolean(row.define), `${key}: an array row has its #define`);
  }
});

test('the research rows apply through the research plugin', () => {
  for (const [key, row] of Object.entries(research.keys)) {
    assert.equal(typeof row.apply, 'function', key);
    assert.equal(row.apply, research.keys.strictMath.apply, `${key}: one function for the research rows`);
  }
});

// README, "Uniforms (names are a contract)": the rows name each one once, and nothing else.
const UNIFORM_ROWS = {
  lights: ['lightPositions', 'lightColors'],
  texture: ['diffuseTexture'],
  normalMap: ['normalMap'],
  envMap: ['environmentMap'],
  exposure: ['exposure'],
  roughness: ['roughness'],
  bumpiness: ['bumpiness'],
};

test("the rows name the contract's uniforms, each fed by one row", () => {
  const named = Object.fromEntries(
    Object.entries(KEYS)
      .map(([key, row]) => [key, uniformsOf(row)])
      .filter(([, u]) => u.length),
  );
  assert.deepEqual(named, UNIFORM_ROWS);
  assert.equal(KEYS.lights.define, 'NUM_LIGHTS');
  assert.deepEqual(
    Object.keys(KEYS).filter((key) => KEYS[key].define),
    ['lights'],
    'only the lights are arrays',
  );
});

const SHADER_VALUES = [
  ['exposure', 14, 2 ** 14],
  ['roughness', -16, 2 ** -16],
  ['bumpiness', 0, 1],
  ['normalLength', 0.3, 0.3],
];
for (const [key, value, expected] of SHADER_VALUES) {
  test(`toUniform: ${key}=${value} reaches the shader as ${expected}`, () => {
    assert.equal(toUniform(KEYS[key], value), expected);
  });
}

const LABELLED = [...Object.entries(KEYS), ...Object.entries(RESEARCH_KEYS)].filter(([, row]) => row.folder);
for (const [key, row] of LABELLED) {
  test(`panel key ${key}: a folder that exists, a label and a tooltip in Spanish and English`, () => {
    assert.ok(row.folder in { ...FOLDERS, ...RESEARCH_FOLDERS }, `${key}: folder ${row.folder}`);
    for (const lang of ['en', 'es']) {
      assert.ok(row.label?.[lang]?.length > 0, `${key}: label.${lang}`);
      assert.ok(row.tip?.[lang]?.length > 10, `${key}: tip.${lang}`);
    }
    for (const value of row.values ?? []) {
      if (row.valueLabels) for (const lang of ['en', 'es']) assert.ok(row.valueLabels[value]?.[lang], `${key}=${value}: ${lang} label`);
    }
  });
}

test('the shipped schema has no research key; with the plugin merged it reads them from the URL', () => {
  const search = '?shading=gouraud&strictMath=1&exposure=12';
  const rows = { ...KEYS };
  const shipped = createSchema(rows).parse(search);
  assert.deepEqual(shipped.unknown, ['shading', 'strictMath']);
  assert.ok(!Object.keys(RESEARCH_KEYS).some((k) => k in KEYS), 'no research key in js/keys.js');
  const offered = mergePlugin(research, { rows, folders: { ...FOLDERS }, strings: {}, lesson: 'envMapping' });
  assert.ok(!offered.includes('shading') && offered.includes('mipmaps'), 'envMapping offers mipmaps, not Gouraud');
  const merged = createSchema(rows).parse(search);
  assert.deepEqual(merged.unknown, []);
  assert.equal(merged.state.shading, 'gouraud');
  assert.equal(merged.state.strictMath, true);
});

const BAD_PLUGINS = [
  ['no install', { name: 'x', keys: {} }, /exports default \{ name, keys, install/],
  [
    'a key the page has',
    { name: 'x', keys: { exposure: { apply: () => true } }, install() {} },
    /x declares 'exposure', which the page already has/,
  ],
  [
    'a row without apply',
    { name: 'x', keys: { glow: { default: 0 } }, install() {} },
    /x: key 'glow' needs an apply\(page, key\) function/,
  ],
];
for (const [name, plugin, message] of BAD_PLUGINS) {
  test(`a plugin with ${name} is refused`, () => {
    assert.throws(() => mergePlugin(plugin, { rows: { ...KEYS }, folders: {}, strings: {}, lesson: 'phong' }), message);
  });
}

test('size is parsed once, as WIDTHxHEIGHT', () => {
  assert.deepEqual(parseSize('512x256'), { width: 512, height: 256 });
  assert.throws(() => parseSize('512'), /size must be WIDTHxHEIGHT/);
});
