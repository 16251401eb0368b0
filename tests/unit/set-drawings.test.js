// The diagnosis's drawings of sets (course/grade/set-drawings.js) draw the scenes a request names
// first in that order, stop at the first scene `keep` says no to, and draw only the rest when the
// set is asked for again: the order a set is drawn in changes how soon a drawing that will not do
// stops, never what is kept. A stubbed render worker draws each scene as a flat colour; no browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createSetDrawings } from '../../course/grade/set-drawings.js';
import { readKitPages } from '../../course/kit/pages.js';
import { DRAWN, canCombine } from '../../course/mistakes/catalogue.js';
import { encodePng } from '../../infra/png.js';
import { REPO_ROOT } from '../../course/grade/grade.js';

const PAGE = 'phong.html';
const SIZE = 4;
const NAMES = ['a', 'b', 'c'];
const SCENES = { size: `${SIZE}x${SIZE}`, pages: { phong: NAMES.map((name) => ({ name, points: 1, params: {} })) } };
const flat = (value) => ({ width: SIZE, height: SIZE, data: Buffer.alloc(SIZE * SIZE * 4, value) });
const ENTRIES = DRAWN.filter((m) => m.page === PAGE);
const PAIR = ENTRIES.flatMap((a, i) => ENTRIES.slice(i + 1).map((b) => [a, b])).find((pair) => canCombine(pair));

// A worker recording the scenes it is asked for, in the order it draws them.
function stubWorker() {
  const asked = [];
  const ok = { shaderErrors: [], compiled: true, failure: null, errors: [], pageErrors: [], warnings: [] };
  return {
    asked,
    async renderPage(job, scenes, { stop, each = () => true, ordered = false }) {
      asked.push({ names: scenes.map((s) => s.name), ordered, drawn: [] });
      const result = { compile: ok, scenes: [], trouble: null };
      if (stop(ok)) return result;
      for (const [i, scene] of scenes.entries()) {
        asked.at(-1).drawn.push(scene.name);
        result.scenes[i] = { ...ok, png: encodePng(flat(NAMES.indexOf(scene.name) * 40)) };
        if (each(i, result.scenes[i]) === false) break;
      }
      return result;
    },
  };
}

const CASES = [
  { what: 'no order asked', first: null, names: ['a', 'b', 'c'], ordered: false },
  { what: 'one scene first', first: ['c'], names: ['c', 'a', 'b'], ordered: true },
  { what: 'every scene in an order', first: ['b', 'c', 'a'], names: ['b', 'c', 'a'], ordered: true },
];

for (const c of CASES) {
  test(`set drawings: ${c.what}, a drawing stopped, then asked for whole`, async () => {
    const work = fs.mkdtempSync(path.join(os.tmpdir(), 'set-drawings-test-'));
    try {
      const { solution, kit } = readKitPages(REPO_ROOT);
      const references = { [PAGE]: Object.fromEntries(NAMES.map((n) => [n, { image: flat(128) }])) };
      const drawings = createSetDrawings({ solution, kit, scenes: SCENES, references, work, kitUrl: () => 'http://127.0.0.1/stub' });
      const worker = stubWorker();
      const told = [];
      const got = await drawings.request(PAIR, worker, (name) => told.push(name) && false, c.first);
      assert.equal(got, null, 'a drawing keep says no to is no drawing');
      assert.deepEqual(worker.asked[0], { names: c.names, ordered: c.ordered, drawn: [c.names[0]] });
      assert.deepEqual(told, [c.names[0]]);
      // Asked again, whole: the scene drawn is kept, the rest drawn.
      const whole = await drawings.request(PAIR, worker);
      assert.deepEqual(Object.keys(whole).sort(), NAMES);
      assert.deepEqual(worker.asked[1].drawn, c.names.slice(1).sort());
      assert.equal(drawings.stats.setRenders, NAMES.length);
    } finally {
      fs.rmSync(work, { recursive: true, force: true });
    }
  });
}
