// A drawing of the catalogue that fails twice (a timeout on a busy machine) must not change what a
// page is told: the diagnosis says it could not search, and draws that entry again when next asked,
// instead of leaving it out of every later page's search. A stubbed render worker draws each
// entry as a flat colour of its own; no browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createDiagnosis, DiagnosisTrouble } from '../../course/grade/diagnosis.js';
import { troubleText } from '../../course/grade/render-jobs.js';
import { pageReason } from '../../course/grade/rows.js';
import { readKitPages } from '../../course/kit/pages.js';
import { DRAWN } from '../../course/mistakes/catalogue.js';
import { PageTimeout } from '../../infra/timeout.js';
import { encodePng } from '../../infra/png.js';
import { REPO_ROOT } from '../../course/grade/grade.js';

const PAGE = 'phong.html';
const ENTRIES = DRAWN.filter((m) => m.page === PAGE);
const SIZE = 8;
const SCENES = { size: `${SIZE}x${SIZE}`, pages: { phong: ['a', 'b'].map((name) => ({ name, points: 1, params: {} })) } };
const flat = (r, g = 0, b = 0) => {
  const data = Buffer.alloc(SIZE * SIZE * 4);
  for (let i = 0; i < data.length; i += 4) data.set([r, g, b, 255], i);
  return { width: SIZE, height: SIZE, data };
};
// Each entry its own red, far apart under the metric's threshold; the solution grey.
const colourOf = (key) => flat(10 + 9 * ENTRIES.findIndex((m) => m.id === key), key.includes('+') ? 200 : 0);
const REFERENCE = flat(128, 128, 128);
const TIMED_OUT = troubleText(new PageTimeout('a scene', 1000));

// A render worker whose first drawing of `flaky` fails twice, as renderPage reports it.
function stubWorker(flaky) {
  const calls = new Map();
  const ok = { shaderErrors: [], compiled: true, failure: null, errors: [], pageErrors: [], warnings: [] };
  return {
    calls,
    async renderPage(job, scenes, { stop, each = () => true }) {
      const key = path.basename(job.composedFile, '.html');
      calls.set(key, (calls.get(key) ?? 0) + 1);
      if (key === flaky && calls.get(key) === 1) return { compile: null, scenes: [{ trouble: TIMED_OUT }], trouble: TIMED_OUT };
      const result = { compile: ok, scenes: [], trouble: null };
      if (stop(ok)) return result;
      for (const [i] of scenes.entries()) {
        result.scenes[i] = { ...ok, png: encodePng(colourOf(key)) };
        if (each(i, result.scenes[i]) === false) break;
      }
      return result;
    },
  };
}

test('a catalogue drawing that fails twice is said as trouble, then drawn again, never dropped', async () => {
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'diagnosis-trouble-'));
  try {
    const { solution, kit } = readKitPages(REPO_ROOT);
    const flaky = ENTRIES[3];
    const worker = stubWorker(flaky.id);
    const diagnosis = createDiagnosis({
      solution,
      kit,
      scenes: SCENES,
      references: { [PAGE]: { a: { image: REFERENCE }, b: { image: REFERENCE } } },
      lessons: [PAGE],
      work,
      kitUrl: () => 'http://127.0.0.1/stub',
    });
    // The student made exactly the flaky entry's mistake.
    const images = { a: colourOf(flaky.id), b: colourOf(flaky.id) };
    const results = ['a', 'b'].map((name) => ({ name, pass: false }));
    const ask = () => diagnosis.diagnose({ page: PAGE, scenes: results, images, worker, job: null });
    await assert.rejects(ask(), (err) => err instanceof DiagnosisTrouble && err.trouble === TIMED_OUT);
    const found = await ask();
    assert.equal(worker.calls.get(flaky.id), 2, 'the entry that failed is drawn again');
    assert.ok(
      ENTRIES.every((m) => worker.calls.get(m.id) === (m === flaky ? 2 : 1)),
      'every other entry drawn once',
    );
    assert.deepEqual(
      found.matches.map((set) => set.map((m) => m.id)),
      [[flaky.id]],
    );
    assert.equal(found.partial, false);
  } finally {
    fs.rmSync(work, { recursive: true, force: true });
  }
});

test('the reason of a page whose search could not be made says so, as trouble', () => {
  const page = {
    problem: '',
    compileErrors: [],
    shaderErrors: [],
    scenes: [{ name: 'side-light', pass: false, offShare: 0.2, trouble: false }],
    score: 75,
    diagnosis: null,
    asGiven: false,
    diagnosisTrouble: TIMED_OUT,
  };
  assert.equal(
    pageReason(PAGE, page),
    `${PAGE}: 75 — fails side-light; ${PAGE}: known mistakes not searched, a drawing of them ${TIMED_OUT}`,
  );
  assert.equal(pageReason(PAGE, { ...page, diagnosisTrouble: undefined }), `${PAGE}: 75 — fails side-light`);
});
