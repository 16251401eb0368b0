// The diagnosis's predicted distance (course/grade/prediction.js) sums only where an entry changes
// the render, beside distances it keeps: on real renders of the lesson pages (the suite's
// references), it must give the pixel-by-pixel sum it stands for, with and without an entry and an
// output mistake's map, and stop only past the limit it is given.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { decodePng } from '../../infra/png.js';
import { CLEAR_RGB } from '../../lesson/metric.js';
import { predictedDistance, STRIDE } from '../../course/grade/prediction.js';
import { aligned } from '../../course/grade/candidates.js';

const png = (name) => decodePng(fs.readFileSync(new URL(`../references/${name}.png`, import.meta.url)));
const scenes = (a, b) => ({ one: png(a), two: png(b) });
const NAMES = ['one', 'two'];

// What the prediction stands for, read off its definition: every sampled pixel and channel of the
// set's render plus the entry's change, clamped, mapped where the reference is not the clear colour.
function direct(set, entry, reference, student, table) {
  let sum = 0;
  for (const n of NAMES) {
    const { width, height } = reference[n];
    const [s, r, x] = [set[n].data, reference[n].data, student[n].data];
    const e = entry ? entry[n].data : r;
    for (let y = 0; y < height; y += STRIDE)
      for (let xx = 0; xx < width; xx += STRIDE) {
        const i = (y * width + xx) * 4;
        const clear = r[i] === CLEAR_RGB[0] && r[i + 1] === CLEAR_RGB[1] && r[i + 2] === CLEAR_RGB[2];
        for (let c = 0; c < 4; c++) {
          const v = Math.min(255, Math.max(0, s[i + c] + e[i + c] - r[i + c]));
          sum += Math.abs((table && c < 3 && !clear ? Math.round(table[c][v]) : v) - x[i + c]);
        }
      }
  }
  return sum;
}

const reference = scenes('phong/default', 'phong/cube');
const set = scenes('phong/earth-above-left', 'phong/bunny');
const entry = scenes('phong/earth-below-behind', 'phong/default');
const student = scenes('phong/bunny', 'phong/earth-above-left');
// An output mistake's map: a darker curve, not a whole number everywhere (pixelMap's are medians).
const curve = Array.from({ length: 256 }, (_, v) => 255 * (v / 255) ** 1.7 + 0.4);
const table = [curve, curve, curve];

const CASES = [
  { what: 'the set alone', entry: null, table: null },
  { what: 'the set plus an entry', entry, table: null },
  { what: 'the set mapped', entry: null, table },
  { what: 'the set plus an entry, mapped', entry, table },
];

for (const c of CASES) {
  test(`prediction: ${c.what} is the pixel-by-pixel sum`, () => {
    const want = direct(set, c.entry, reference, student, c.table);
    assert.ok(want > 0);
    assert.equal(predictedDistance(set, c.entry, reference, student, NAMES, c.table), want);
    // Asked again (its distances kept), the same.
    assert.equal(predictedDistance(set, c.entry, reference, student, NAMES, c.table), want);
  });

  test(`prediction: ${c.what} stops only past its limit`, () => {
    const want = direct(set, c.entry, reference, student, c.table);
    for (const per of [1, 0.7]) {
      assert.equal(predictedDistance(set, c.entry, reference, student, NAMES, c.table, { above: want / per, per }), want);
      const cut = predictedDistance(set, c.entry, reference, student, NAMES, c.table, { above: (0.3 * want) / per, per });
      assert.ok(cut / per > (0.3 * want) / per && cut <= want, `${cut} against ${want}`);
    }
  });
}

test('prediction: an entry drawing the reference adds nothing to the set', () => {
  assert.equal(predictedDistance(set, reference, reference, student, NAMES), predictedDistance(set, null, reference, student, NAMES));
});

// The look by direction (candidates.js aligned) sums its cosines only where an entry changes the
// render; read off its definition over every sampled pixel, the order must be the same.
function directCos(entryImages, images, reference, student) {
  let [dot, ee, xx] = [0, 0, 0];
  for (const n of NAMES) {
    const { width, height } = reference[n];
    const [e, r, a, x] = [entryImages[n].data, reference[n].data, images[n].data, student[n].data];
    for (let y = 0; y < height; y += STRIDE)
      for (let xi = 0; xi < width; xi += STRIDE)
        for (let c = 0; c < 3; c++) {
          const i = (y * width + xi) * 4 + c;
          dot += (e[i] - r[i]) * (x[i] - a[i]);
          ee += (e[i] - r[i]) ** 2;
          xx += (x[i] - a[i]) ** 2;
        }
  }
  return dot / Math.sqrt(ee * xx);
}

test('aligned: the entries in the order of their cosine over every sampled pixel, those above its floor', () => {
  const open = [
    { entry: { id: 'a' }, images: entry },
    { entry: { id: 'b' }, images: scenes('phong/cube', 'phong/bunny') },
    { entry: { id: 'c' }, images: scenes('phong/exposure-max', 'phong/teapot') },
    { entry: { id: 'd' }, images: scenes('phong/bunny', 'phong/earth-above-left') },
    { entry: { id: 'e' }, images: scenes('phong/earth', 'phong/earth-above-left') },
    { entry: { id: 'f' }, images: scenes('phong/roughness-max', 'phong/exposure-min') },
  ];
  const cosines = open.map((s) => ({ id: s.entry.id, cos: directCos(s.images, set, reference, student) }));
  const want = cosines
    .filter((c) => c.cos > 0.1)
    .sort((p, q) => q.cos - p.cos)
    .map((c) => c.id);
  assert.ok(want.length >= 2 && want.length < open.length, `cosines ${JSON.stringify(cosines)}`);
  const got = aligned({ images: set, open, reference, student, names: NAMES, skip: new Set(), count: open.length });
  assert.deepEqual(
    got.map((c) => c.add[0].id),
    want,
  );
});
