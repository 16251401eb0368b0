// The diagnosis's prediction of a set's render from its members' changes (the grader's README,
// "Diagnosis"): the sampled distance from the student's renders of the set's render plus one
// entry's change to the reference, and of an output mistake's pixel map applied to it. The search
// ranks every open entry, and every pair with an output mistake, with it at every step, so it is
// summed only where it can differ from a distance known already: an entry's render differs from
// the reference on part of the surface only (never on the clear colour around it), and elsewhere
// the term is the set's own distance, read once a step. The same integers in another order: the
// sum is exactly the pixel-by-pixel one.
import { CLEAR_RGB } from '../../lesson/metric.js';

// Pixels the ranking reads: every STRIDE-th row and column (likeness.js's l1 reads the same).
export const STRIDE = 2;

const isClear = (r, i) => r[i] === CLEAR_RGB[0] && r[i + 1] === CLEAR_RGB[1] && r[i + 2] === CLEAR_RGB[2];

// A cache keyed by two or three objects (images' pixel arrays, a pixel map), held weakly.
function memo2() {
  const outer = new WeakMap();
  return (a, b, make) => {
    let inner = outer.get(a);
    if (!inner) outer.set(a, (inner = new WeakMap()));
    if (!inner.has(b)) inner.set(b, make());
    return inner.get(b);
  };
}
const NO_MAP = {};
const changes = memo2();
const baseBy = new WeakMap(); // map (or NO_MAP) -> memo2 over (set's pixels, student's pixels)

// Where `e` differs from the reference `r` on the sampled pixels, found once a pair: each pixel's
// red byte's offset, its index among the sampled pixels (baseTerms' order), and whether the
// reference shows the clear colour there (which an output mistake's map leaves as it is).
function changesOf(e, r, width, height) {
  return changes(e, r, () => {
    const [at, sample, clear] = [[], [], []];
    let k = 0;
    for (let y = 0; y < height; y += STRIDE)
      for (let x = 0; x < width; x += STRIDE, k++) {
        const i = (y * width + x) * 4;
        if (e[i] === r[i] && e[i + 1] === r[i + 1] && e[i + 2] === r[i + 2] && e[i + 3] === r[i + 3]) continue;
        at.push(i);
        sample.push(k);
        clear.push(isClear(r, i) ? 1 : 0);
      }
    return { at: Int32Array.from(at), sample: Int32Array.from(sample), clear: Uint8Array.from(clear) };
  });
}

/** The sampled pixels (offsets of their red byte) where `e` differs from the reference `r`, found once a pair. */
export const changedPixels = (e, r, width, height) => changesOf(e, r, width, height).at;

const clamp = (v) => (v < 0 ? 0 : v > 255 ? 255 : v);

// One pixel's term: the set's value plus the entry's change, clamped, against the student's;
// with `mapped` (and not on the clear colour), the colour channels mapped first.
function term(s, e, r, x, i, mapped) {
  const [v0, v1, v2] = [clamp(s[i] + e[i] - r[i]), clamp(s[i + 1] + e[i + 1] - r[i + 1]), clamp(s[i + 2] + e[i + 2] - r[i + 2])];
  const v3 = clamp(s[i + 3] + e[i + 3] - r[i + 3]);
  const colour = mapped
    ? Math.abs(mapped[0][v0] - x[i]) + Math.abs(mapped[1][v1] - x[i + 1]) + Math.abs(mapped[2][v2] - x[i + 2])
    : Math.abs(v0 - x[i]) + Math.abs(v1 - x[i + 1]) + Math.abs(v2 - x[i + 2]);
  return colour + Math.abs(v3 - x[i + 3]);
}

// Each sampled pixel's term of the set's render, mapped by `mapped` (or not), against the
// student's, with their sum: every candidate of a step reads them where its entry changes nothing.
function baseTerms(s, r, x, width, height, mapped) {
  const key = mapped ?? NO_MAP;
  if (!baseBy.has(key)) baseBy.set(key, memo2());
  return baseBy.get(key)(s, x, () => {
    const terms = new Int32Array(Math.ceil(height / STRIDE) * Math.ceil(width / STRIDE));
    let sum = 0;
    let k = 0;
    for (let y = 0; y < height; y += STRIDE)
      for (let xx = 0; xx < width; xx += STRIDE) {
        const i = (y * width + xx) * 4;
        sum += terms[k++] = term(s, r, r, x, i, mapped && !isClear(r, i) ? mapped : null);
      }
    return { terms, sum };
  });
}

// A pixel map's values rounded to the byte they stand for, once a map.
const roundings = new WeakMap();
function rounded(table) {
  if (!roundings.has(table))
    roundings.set(
      table,
      table.map((t) => Int32Array.from(t, (v) => Math.round(v))),
    );
  return roundings.get(table);
}

/**
 * The sampled distance from the student's renders of `setImages` plus `entryImages`' change to
 * the reference, clamped per channel (exact for changes that do not overlap; no entry: the set's
 * render), then, with `table` (pixelMap's), mapped as an output mistake maps it (exact). With
 * `above`, it stops after the first scene past which sum / `per` is past it (the candidate cannot rank).
 */
export function predictedDistance(setImages, entryImages, reference, student, names, table = null, { above = Infinity, per = 1 } = {}) {
  const mapped = table && rounded(table);
  let sum = 0;
  for (const name of names) {
    const { width, height } = reference[name];
    const [s, r, x] = [setImages[name].data, reference[name].data, student[name].data];
    const base = baseTerms(s, r, x, width, height, mapped);
    sum += base.sum;
    if (entryImages) {
      const e = entryImages[name].data;
      const { at, sample, clear } = changesOf(e, r, width, height);
      for (let j = 0; j < at.length; j++) sum += term(s, e, r, x, at[j], clear[j] ? null : mapped) - base.terms[sample[j]];
    }
    if (sum / per > above) return sum;
  }
  return sum;
}
