// The mixed class of the grading benchmark (research/bench/mixed-class.js): a hand-in chosen with
// `only` is the one the whole class holds under its number, and a wrong set is reported with it.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { REPO_ROOT } from '../../course/grade/grade.js';
import { mistake } from '../../course/mistakes/catalogue.js';
import { buildMixedClass, mixedConfusion } from '../../research/bench/mixed-class.js';

const ids = (made) => Object.fromEntries(Object.entries(made).map(([p, list]) => [p, list.map((m) => m.id)]));

test('buildMixedClass with `only` writes just those hand-ins, each as the whole class has it', () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-mixed-'));
  try {
    const all = buildMixedClass(path.join(tmp, 'all'), 12, REPO_ROOT);
    const some = buildMixedClass(path.join(tmp, 'some'), 12, REPO_ROOT, 25, new Set([3, 10]));
    assert.deepEqual(
      some.map((h) => h.handin),
      [3, 10],
    );
    for (const h of some) assert.deepEqual(ids(h.made), ids(all[h.handin].made));
    assert.equal(fs.readdirSync(path.join(tmp, 'some')).length, 2);
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

test('mixedConfusion counts a set among the alternatives of only mistakes made, and numbers a wrong one', () => {
  const made = [
    { handin: 4, made: { 'phong.html': [mistake('phong-l-not-normalised')], 'envMapping.html': [], 'normalMapping.html': [] } },
    {
      handin: 9,
      made: { 'phong.html': [mistake('phong-phong-lobe'), mistake('phong-v-reversed')], 'envMapping.html': [], 'normalMapping.html': [] },
    },
  ];
  const page = (matches, partial = false) => ({
    scenes: [{ pass: false }],
    diagnosis: { matches: matches.map((s) => s.map((id) => ({ id }))), partial },
  });
  const graded = [
    { pages: { 'phong.html': page([['phong-inverse-distance'], ['phong-l-not-normalised']]) } },
    { pages: { 'phong.html': page([['phong-no-specular']]) } },
  ];
  const counts = mixedConfusion(made, graded);
  assert.equal(counts.right, 1);
  assert.equal(counts.wrong, 1);
  assert.deepEqual(counts.wrongCases, [
    { handin: 9, page: 'phong.html', made: ['phong-phong-lobe', 'phong-v-reversed'], named: ['phong-no-specular'] },
  ]);
});
