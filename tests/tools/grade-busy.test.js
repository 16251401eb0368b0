// A grade must not depend on how busy the machine is. Correct hand-ins (the solution and its
// CORRECT_REWRITES) and one with an endless loop are graded on four public scenes while a busy
// process spins on every core, twice at once: every page of a correct hand-in must score 100
// both times, and the two grades.csv and report.html must be the same bytes (the failures this
// guards against: bench RESULTS, "Grading under load" and "A grading run started again").
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { grade } from '../../course/grade/grade.js';
import { DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { readKitPages } from '../../course/kit/pages.js';
import { LESSONS } from '../../lesson/pages.js';
import { CORRECT_REWRITES } from '../../course/mistakes/rewrites.js';
import { applyEdits } from '../../course/mistakes/edits.js';
import { readmeFor, zipFiles } from '../fixtures/handin-zips.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-grade-busy-'));
const inputs = path.join(tmp, 'inputs');
const { solution } = readKitPages(ROOT);

// The solution, then one hand-in per correct rewrite (the rewritten page with the other two solved).
const CORRECT = [{ name: 'solution', edits: {} }, ...CORRECT_REWRITES.map((v) => ({ name: v.name, edits: { [v.page]: v.edits } }))];

// The endless loop goes in the middle lesson, envMapping: phong is drawn before it on the same
// browser, and normalMapping (the page that scored 66.7) after it, on the browser started to
// replace the hung one, cold and under load. Looping in phong also drew envMapping there, for
// 12 more CPU-seconds of the file's 110 and nothing the normalMapping page does not show.
const LOOP = [
  'gl_FragColor = vec4(color, 1.0);',
  'float x = 1.0; while (x > 0.0) { x += 1.0; color += vec3(1e-6); }\n  gl_FragColor = vec4(color, 1.0);',
];
const LOOPING = `VID_practica03_Grupo${50 + CORRECT.length}.zip`;
// Of the public scenes, the default of each page and the one that failed under load
// (normalMapping bumpiness-max): what is under test is the load, not the scenes, which
// the grader's main test grades in full. Fewer renders keep the spinning short.
const BUSY_SCENES = { phong: ['default'], envMapping: ['default'], normalMapping: ['default', 'bumpiness-max'] };
const SCENES = path.join(tmp, 'busy-scenes.json');
const busy = [];
const runs = [];

before(async () => {
  fs.mkdirSync(inputs);
  const all = JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8'));
  const pages = Object.fromEntries(
    Object.entries(BUSY_SCENES).map(([page, names]) => [page, all.pages[page].filter((s) => names.includes(s.name))]),
  );
  assert.deepEqual(
    Object.values(pages).map((l) => l.length),
    Object.values(BUSY_SCENES).map((l) => l.length),
    'a scene named here is missing from lesson/scenes.json',
  );
  fs.writeFileSync(SCENES, JSON.stringify({ ...all, pages }));
  CORRECT.forEach((c, i) => {
    const pages = Object.fromEntries(
      LESSONS.map((p) => [p, c.edits[p] ? applyEdits(solution[p], c.edits[p], `${p}, ${c.name}`) : solution[p]]),
    );
    fs.writeFileSync(
      path.join(inputs, `VID_practica03_Grupo${String(50 + i)}.zip`),
      zipFiles({ ...pages, 'README.md': readmeFor(50 + i) }),
    );
  });
  const looping = {
    ...Object.fromEntries(LESSONS.map((p) => [p, solution[p]])),
    'envMapping.html': applyEdits(solution['envMapping.html'], [LOOP], 'endless loop'),
  };
  fs.writeFileSync(path.join(inputs, LOOPING), zipFiles({ ...looping, 'README.md': readmeFor(50 + CORRECT.length) }));
  // One spinning process per core, as another test run or a build would, from the moment the
  // first grading has its pages warm (onProgress with done 0) to the end: every hand-in, the
  // endless loop's and the control's included, is drawn on a loaded machine. The start-up
  // (pristine pages, under the render's PRISTINE_OPEN_MS) runs none of a student's
  // shaders and under load only made this test slower.
  const spin = () => {
    if (busy.length) return;
    for (let i = 0; i < os.availableParallelism(); i++) busy.push(spawn(process.execPath, ['-e', 'for (;;) {}'], { stdio: 'ignore' }));
  };
  // Both gradings at once: each loads the machine for the other too, and their waits on the
  // endless loop overlap. A short limit, so the loop costs little; a correct render over it is
  // tried again.
  runs.push(
    ...(await Promise.all(
      ['first', 'second'].map(async (run) => {
        const out = path.join(tmp, run);
        const onProgress = ({ done }) => done === 0 && spin();
        return {
          out,
          result: await grade({ inputs: [inputs], out, sceneFiles: [SCENES], jobs: 2, timeoutMs: 3_000, workRoot: tmp, onProgress }),
        };
      }),
    )),
  );
});

after(() => {
  for (const child of busy) child.kill('SIGKILL');
  fs.rmSync(tmp, { recursive: true, force: true });
});

test('the spinning processes ran through both gradings', () => {
  assert.equal(busy.length, os.availableParallelism());
  for (const child of busy) assert.equal(child.exitCode, null, 'a busy process ended early: the machine was not loaded');
});

for (const [i, c] of CORRECT.entries()) {
  test(`a correct hand-in (${c.name}) scores 100 on every page in both gradings of a busy machine`, () => {
    for (const { result } of runs) {
      const row = result.rows[i];
      assert.deepEqual(row.pages, { phong: 100, envMapping: 100, normalMapping: 100 }, `${row.file}: ${row.reason}`);
      assert.equal(row.total, 100);
      assert.equal(row.reason, '');
      for (const page of LESSONS) assert.equal(result.graded[i].pages[page].diagnosis, null, `${page}: a correct page is given no mistake`);
    }
  });
}

test('the endless loop is flagged for a look by hand, and its other pages score 100', () => {
  for (const { result } of runs) {
    const row = result.rows.find((r) => r.file.endsWith(LOOPING));
    assert.match(row.reason, /envMapping\.html: default timed out twice — check this hand-in by hand/);
    assert.deepEqual(row.pages, { phong: 100, envMapping: 0, normalMapping: 100 }, row.reason);
  }
});

// report.html too: the two gradings retry different steps (a render over the short limit on a
// busy machine), and how often a browser was restarted is no part of any output.
for (const file of ['grades.csv', 'report.html'])
  test(`the same hand-ins graded twice give the same ${file}, byte for byte`, () => {
    const [a, b] = runs.map(({ out }) => fs.readFileSync(path.join(out, file)));
    assert.equal(a.toString(), b.toString());
    assert.ok(a.equals(b));
  });
