// The lesson material's uniforms: the settings rows (KEYS) name them, the page's
// shaders decide which exist. Read from the real pages, as solution and as the kit students get,
// and from those pages' shaders edited the way a student edits them before Reload shaders.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { KEYS } from '../../js/keys.js';
import { PAGES, SHADER_IDS } from '../../lesson/pages.js';
import { createLessonMaterial, declaredUniforms, LIGHTS } from '../../js/material.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { readKitPages } from '../../course/kit/pages.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const { solution, kit } = readKitPages(ROOT);
const [VERTEX, FRAGMENT] = SHADER_IDS;

/** { vertex, fragment } of a page's text. */
function sourcesOf(html) {
  const tags = shaderSources(html);
  return { vertex: tags[VERTEX], fragment: tags[FRAGMENT] };
}
const withFragment = (sources, edit) => ({ ...sources, fragment: edit(sources.fragment) });
const names = (material) => Object.keys(material.uniforms).sort();

// What each page's shaders declare: the lit pages get the lights and NUM_LIGHTS, the others not.
const PAGE_UNIFORMS = {
  'simpleTexture.html': { uniforms: ['diffuseTexture'], lights: false },
  'phong.html': { uniforms: ['diffuseTexture', 'exposure', 'lightColors', 'lightPositions', 'roughness'], lights: true },
  'envMapping.html': { uniforms: ['environmentMap'], lights: false },
  'normalMapping.html': {
    uniforms: ['bumpiness', 'diffuseTexture', 'exposure', 'lightColors', 'lightPositions', 'normalMap', 'roughness'],
    lights: true,
  },
};

test('the table covers every page of the course', () => {
  assert.deepEqual(Object.keys(PAGE_UNIFORMS).sort(), [...PAGES].sort());
});

for (const [page, expected] of Object.entries(PAGE_UNIFORMS)) {
  for (const [form, pages] of [
    ['solution', solution],
    ['kit', kit],
  ]) {
    test(`${page} (${form}): the uniforms its shaders declare, NUM_LIGHTS only with the lights`, () => {
      const { material } = createLessonMaterial({ sources: sourcesOf(pages[page]), rows: KEYS });
      assert.deepEqual(names(material), expected.uniforms);
      assert.deepEqual(material.defines, expected.lights ? { NUM_LIGHTS: LIGHTS.length } : {});
      if (expected.lights) assert.equal(material.uniforms.lightPositions.value.length, LIGHTS.length);
    });
  }
}

const DECLARATION_CASES = [
  ['one per line', 'uniform float exposure;\nuniform sampler2D diffuseTexture;', ['diffuseTexture', 'exposure']],
  ['an array sized by a #define', 'uniform vec3 lightPositions[NUM_LIGHTS];', ['lightPositions']],
  ['a precision qualifier', 'uniform highp float roughness;', ['roughness']],
  ['line and block comments', '// uniform float exposure;\n/* uniform float bumpiness;\n */ uniform float roughness;', ['roughness']],
  ['varyings and attributes are not uniforms', 'varying vec2 vUv;\nattribute vec3 tangent;', []],
];
for (const [name, fragment, expected] of DECLARATION_CASES) {
  test(`declaredUniforms: ${name}`, () => {
    assert.deepEqual([...declaredUniforms({ vertex: '', fragment })].sort(), expected);
  });
}

test('a uniform no row feeds is left to three.js: the layer creates nothing for it', () => {
  const sources = withFragment(sourcesOf(solution['simpleTexture.html']), (f) => `uniform float glow;\n${f}`);
  const { material } = createLessonMaterial({ sources, rows: KEYS });
  assert.deepEqual(names(material), ['diffuseTexture']);
});

test('a uniform starts as its row says: a texture unbound, a slider at its default as the shader gets it', () => {
  const sources = sourcesOf(solution['normalMapping.html']);
  const { material } = createLessonMaterial({ sources, rows: KEYS });
  for (const name of ['diffuseTexture', 'normalMap']) assert.equal(material.uniforms[name].value, null, name);
  assert.equal(material.uniforms.exposure.value, 2 ** KEYS.exposure.default);
  assert.equal(material.uniforms.roughness.value, 2 ** KEYS.roughness.default);
  assert.equal(material.uniforms.bumpiness.value, 2 ** KEYS.bumpiness.default);
});

test('new sources bring their uniforms (the keys to apply), drop the others, in the same object', () => {
  const original = sourcesOf(solution['simpleTexture.html']);
  const lesson = createLessonMaterial({ sources: original, rows: KEYS });
  const { uniforms } = lesson.material; // what lab.uniforms holds
  const rough = withFragment(original, (f) => `uniform float roughness;\n${f}`);
  assert.deepEqual(lesson.declare(rough), ['roughness']);
  assert.equal(lesson.material.uniforms, uniforms);
  assert.deepEqual(names(lesson.material), ['diffuseTexture', 'roughness']);
  const made = uniforms.roughness;
  made.value = 0.25; // as the roughness handler would set it

  assert.deepEqual(lesson.declare(original), []);
  assert.deepEqual(names(lesson.material), ['diffuseTexture']);
  assert.equal(lesson.declared.roughness, made, 'its row still reaches it');
  assert.deepEqual(lesson.declare(rough), [], 'declared before: its value is current, nothing to apply');
  assert.equal(uniforms.roughness, made);
  assert.equal(uniforms.roughness.value, 0.25);
});

test('declaring the lights on an unlit page adds both arrays and NUM_LIGHTS; dropping them removes it', () => {
  const envMapping = sourcesOf(solution['envMapping.html']);
  const lesson = createLessonMaterial({ sources: envMapping, rows: KEYS });
  assert.equal(lesson.declared.lightPositions, undefined);
  const lit = withFragment(envMapping, (f) => `uniform vec3 lightPositions[NUM_LIGHTS];\nuniform vec3 lightColors[NUM_LIGHTS];\n${f}`);
  assert.deepEqual(lesson.declare(lit), ['lights']);
  assert.deepEqual(lesson.material.defines, { NUM_LIGHTS: LIGHTS.length });
  lesson.declare(envMapping);
  assert.deepEqual(lesson.material.defines, {});
  assert.ok(!('lightPositions' in lesson.material.uniforms));
});

test('resize gives the lights another count and NUM_LIGHTS follows, recompiling; a page without lights is untouched', () => {
  const phong = createLessonMaterial({ sources: sourcesOf(solution['phong.html']), rows: KEYS });
  const version = phong.material.version;
  phong.resize('lights', 3);
  assert.equal(phong.material.defines.NUM_LIGHTS, 3);
  assert.equal(phong.material.uniforms.lightPositions.value.length, 3);
  assert.equal(phong.material.uniforms.lightColors.value.length, 3);
  assert.ok(phong.material.version > version, 'needsUpdate set');
  const again = phong.material.version;
  phong.resize('lights', 3);
  assert.equal(phong.material.version, again, 'same count: no recompile');

  const envMapping = createLessonMaterial({ sources: sourcesOf(solution['envMapping.html']), rows: KEYS });
  envMapping.resize('lights', 3);
  assert.deepEqual(envMapping.material.defines, {});
  assert.deepEqual(names(envMapping.material), ['environmentMap']);
});
