// The search's own steps on made-up renders (course/grade/explain.js): a step that comes closer
// by less than IMPROVE is taken on trial, and kept only when the next step reaches what two steps
// would; a page on which nothing is named is searched again from the next closest entry.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mistake } from '../../course/mistakes/catalogue.js';
import { explainPage, IMPROVE, BEAM } from '../../course/grade/explain.js';
import { ALIGNED } from '../../course/grade/grow.js';
import { explainWorld, setKey } from '../harness/explain-world.js';

const SIZE = 32;
const SCENES = ['one', 'two'];

// A render: grey 100, each region [x0, x1) of rows 0-7 set to its own value or `value`.
function render(regions, value = 180) {
  return Object.fromEntries(
    SCENES.map((scene) => {
      const data = new Uint8ClampedArray(SIZE * SIZE * 4).fill(100);
      for (let i = 3; i < data.length; i += 4) data[i] = 255;
      for (const [x0, x1, v = value] of regions)
        for (let y = 0; y < 8; y++) for (let x = x0; x < x1; x++) for (let c = 0; c < 3; c++) data[(y * SIZE + x) * 4 + c] = v;
      return [scene, { width: SIZE, height: SIZE, data }];
    }),
  );
}

// Two entries whose changes overlap: each alone draws its own region, together they draw a third
// as well (as a light from the other side with 1/r does), so neither alone comes IMPROVE closer.
const A = mistake('phong-no-exposure');
const B = mistake('phong-h-not-normalised');
const C = mistake('phong-world-space');
// A look-alike: a shade over both regions, closer to the student's than A or B alone, and hiding
// both (a page made dark by exposure left out is close to any dark page).
const D = mistake('phong-no-specular');
const DRAWS = {
  [A.id]: [[0, 8]],
  [B.id]: [[8, 16]],
  [C.id]: [[24, 32]],
  [D.id]: [[0, 16, 150]],
  [setKey([A, D])]: [[0, 16, 150]],
  [setKey([B, D])]: [[0, 16, 150]],
  [setKey([A, B])]: [
    [0, 8],
    [8, 16],
    [16, 32],
  ],
};

function world(entries) {
  const imagesOf = (set) => render(DRAWS[setKey(set)] ?? set.flatMap((m) => DRAWS[m.id]));
  return explainWorld({ entries, scenes: SCENES, reference: render([]), imagesOf, student: imagesOf([A, B]) });
}

test('explainPage: a stalled step taken on trial is kept when the next step confirms it', async () => {
  const w = world([A, B]);
  // Each alone leaves 3/4 of the difference: short of IMPROVE, so only the trial finds the pair.
  assert.ok(0.75 > IMPROVE);
  const found = await explainPage(w);
  assert.equal(found.verdict, 'explained');
  assert.deepEqual(found.set.map((m) => m.id).sort(), [A.id, B.id].sort());
});

test('explainPage: a trial the next step does not confirm is undone, and nothing is named', async () => {
  const w = world([A, C]);
  const found = await explainPage(w);
  assert.equal(found.verdict, 'none');
  assert.deepEqual(found.set, []);
  // The trial's step drew at most what a step may (BEAM predicted, BEAM by scenes, ALIGNED by direction).
  assert.ok(w.drawn.length <= 2 * BEAM + ALIGNED, `${w.drawn.length} drawings`);
});

test('explainPage: a page the search from the closest entry names nothing on is searched from the next', async () => {
  const w = world([D, A, B]);
  // D comes closest (3/8 of the difference left) and hides A and B: from it no step comes closer.
  const found = await explainPage(w);
  assert.equal(found.verdict, 'explained');
  assert.deepEqual(found.set.map((m) => m.id).sort(), [A.id, B.id].sort());
  assert.ok(
    w.drawn.some((set) => set.includes(D.id)),
    'the search went through D first',
  );
});
