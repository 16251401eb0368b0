// The start from a pair (course/grade/pairs.js) on made-up renders: two entries that each come
// closer to the student's renders on one scene and go further on the other take no first step,
// alone or on trial, while the two together draw the page.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mistake } from '../../course/mistakes/catalogue.js';
import { explainPage } from '../../course/grade/explain.js';
import { explainWorld, setKey } from '../harness/explain-world.js';

const SIZE = 32;
const SCENES = ['one', 'two'];

// A render: grey 100, on each scene each region [x0, x1) of rows 0-7 set to 180.
function render(regions) {
  return Object.fromEntries(
    SCENES.map((scene) => {
      const data = new Uint8ClampedArray(SIZE * SIZE * 4).fill(100);
      for (let i = 3; i < data.length; i += 4) data[i] = 255;
      for (const [x0, x1] of regions[scene] ?? [])
        for (let y = 0; y < 8; y++) for (let x = x0; x < x1; x++) for (let c = 0; c < 3; c++) data[(y * SIZE + x) * 4 + c] = 180;
      return [scene, { width: SIZE, height: SIZE, data }];
    }),
  );
}

const P = mistake('phong-no-exposure');
const Q = mistake('phong-h-not-normalised');
const R = mistake('phong-world-space');
// P draws the student's scene one and something the student has not on scene two, Q the
// reverse; R goes further on scene one only, so it is not of the pool (the page fails both).
const DRAWS = {
  [P.id]: { one: [[0, 8]], two: [[16, 24]] },
  [Q.id]: { one: [[24, 32]], two: [[8, 16]] },
  [R.id]: { one: [[16, 20]] },
};
// Regions drawn together: a pair's are its members' (the student's page is its own row).
const together = (set) => ({ one: set.flatMap((m) => DRAWS[m.id].one ?? []), two: set.flatMap((m) => DRAWS[m.id].two ?? []) });
const STUDENTS = {
  pair: { one: [[0, 8]], two: [[8, 16]] },
  // Half of what differs the pair does not draw: short of two steps' worth (IMPROVE², 0.49).
  'pair and more': { one: [[0, 16]], two: [[0, 16]] },
};

function world(entries, student) {
  const imagesOf = (set) => render(setKey(set) === setKey([P, Q]) ? STUDENTS.pair : together(set));
  return explainWorld({ entries, scenes: SCENES, reference: render({}), imagesOf, student: render(STUDENTS[student]) });
}

const CASES = [
  { student: 'pair', entries: [P, Q, R], named: [P.id, Q.id].sort(), verdict: 'explained' },
  { student: 'pair and more', entries: [P, Q, R], named: [], verdict: 'none' },
];

for (const { student, entries, named, verdict } of CASES)
  test(`explainPage: no first step, a page drawn by ${student}: ${verdict}`, async () => {
    const w = world(entries, student);
    const found = await explainPage(w);
    assert.equal(found.verdict, verdict);
    assert.deepEqual(found.set.map((m) => m.id).sort(), named);
    // The pool is P and Q (R fails one scene of the two): their pair is the first drawing, and
    // where it does not start a search, the only one (refine draws R in a member's place after).
    assert.deepEqual(w.drawn[0].sort(), [P.id, Q.id].sort());
    if (verdict === 'none') assert.equal(w.drawn.length, 1);
  });
