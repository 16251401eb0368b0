// Which set of known mistakes explains a failing page (the grader's README, "Diagnosis"):
// greedy explain-away. Every entry of the page's lesson is drawn once per run; a set grows one
// entry at a time, the entry whose change to the reference, added to the set's render, comes
// closest to the student's (predicted, nothing drawn), among the best BEAM of which (and
// BEAM more failing just the scenes still unexplained) the set with it is drawn and the closest
// kept. A step must take the residual (what still differs from
// the student's renders) down by IMPROVE at least, and leave no scene further from them, or the
// search stops; it stops too once the set explains the page, at most MAX_SET entries.
// Then the set is named when it explains the student's renders (explains()), or named as a part
// with what else differs (partly), or not at all. Pure: images in, decisions out; drawing a set
// is the caller's `drawSet`.
import { compareImages, PIXEL_THRESHOLD, CLEAR_RGB } from '../../lesson/metric.js';
import { canCombine } from '../mistakes/catalogue.js';

export const MAX_SET = 4;
export const BEAM = 3;
export const IMPROVE = 0.7;
/** Every failing scene: the residual at most RESIDUAL_OFF of the pixels off... */
export const RESIDUAL_OFF = 0.01;
/** ...and its mean at most RESIDUAL_SHARE of the student's mean difference from the solution. */
export const RESIDUAL_SHARE = 0.25;
/** Every passing scene: the set's render passes against the student's, within PASSING_FACTOR x the grading limit. */
export const PASSING_FACTOR = 3;
/** A part: the residual at most PART_SHARE of the difference, summed over the failing scenes and on each. */
export const PART_SHARE = 0.5;
// Look-alikes first differ by less than this mean per channel and pixel, then pass the metric.
const SAME_L1 = 0.05;
// Pixels the ranking reads: every STRIDE-th row and column (the decisions read every pixel).
const STRIDE = 2;

/** Sum of |a - b| over the sampled channels: alpha too (a page writing alpha 0 reads back black). */
function l1(a, b, width, height) {
  let sum = 0;
  for (let y = 0; y < height; y += STRIDE)
    for (let x = 0; x < width; x += STRIDE) {
      const i = (y * width + x) * 4;
      sum += Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) + Math.abs(a[i + 3] - b[i + 3]);
    }
  return sum;
}

// The sampled distance from the student's renders of `set` (images) plus `entry`'s change to the
// reference, clamped per channel (exact for changes that do not overlap).
function predictedDistance(setImages, entryImages, reference, student, names) {
  let sum = 0;
  for (const name of names) {
    const { width, height } = reference[name];
    const [s, e, r, x] = [setImages[name].data, entryImages[name].data, reference[name].data, student[name].data];
    for (let y = 0; y < height; y += STRIDE)
      for (let xx = 0; xx < width; xx += STRIDE) {
        const i = (y * width + xx) * 4;
        for (let c = 0; c < 4; c++) sum += Math.abs(Math.min(255, Math.max(0, s[i + c] + e[i + c] - r[i + c])) - x[i + c]);
      }
  }
  return sum;
}

const sceneDistances = (images, student, names) =>
  names.map((n) => l1(images[n].data, student[n].data, student[n].width, student[n].height));
const sum = (xs) => xs.reduce((a, b) => a + b, 0);

// Whether a step leaves no scene further from the student's than before (within NOISE per
// sampled channel and 5 %): a mistake the student made brings each scene closer or leaves it.
const NOISE = 0.05;
const noWorse = (next, before, student, names) =>
  names.every((n, i) => next[i] <= 1.05 * before[i] + NOISE * 0.75 * (student[n].width / STRIDE) * (student[n].height / STRIDE) * 4);

/** Per scene, the comparison of `images` with the student's: { offShare, meanDiff, pass }. */
export function residuals(images, student, names) {
  return Object.fromEntries(
    names.map((n) => {
      const { offShare, meanDiff, pass } = compareImages(images[n], student[n]);
      return [n, { offShare, meanDiff, pass }];
    }),
  );
}

/**
 * Whether a set's residual explains the student's page: on every failing scene small and much
 * smaller than the student's difference from the solution; on every passing scene the set's
 * render near the student's. `difference` and `residual`: residuals() of the solution and the set.
 */
export function explains(residual, difference, failing, { off = RESIDUAL_OFF, share = RESIDUAL_SHARE } = {}) {
  return Object.entries(residual).every(([n, r]) =>
    failing.has(n) ? r.offShare <= off && r.meanDiff <= share * difference[n].meanDiff : r.offShare <= PASSING_FACTOR * 0.001,
  );
}

const total = (res, names) => names.reduce((s, n) => s + res[n].meanDiff, 0);

// A part: the residual at most PART_SHARE of the difference in sum and on every failing scene,
// and explained outright on at least one failing scene (what else differs is somewhere, not
// everywhere: a set that is only somewhat like the page everywhere is not named).
const isPart = (residual, difference, names) =>
  total(residual, names) <= PART_SHARE * total(difference, names) &&
  names.every((n) => residual[n].meanDiff <= PART_SHARE * difference[n].meanDiff) &&
  names.some((n) => residual[n].pass);

// Whether an entry's renders show nothing of the surface (black, or transparent: alpha 0): such an
// entry would explain a part of any dark page, so it is named only when it explains all of it.
function blank(images, reference) {
  return Object.entries(images).every(([n, { data }]) => {
    const r = reference[n].data;
    let lit = 0;
    let bright = 0;
    for (let i = 0; i < data.length; i += 4 * STRIDE) {
      if (r[i] === CLEAR_RGB[0] && r[i + 1] === CLEAR_RGB[1] && r[i + 2] === CLEAR_RGB[2]) continue;
      lit++;
      if (data[i + 3] > 0 && Math.max(data[i], data[i + 1], data[i + 2]) > 8) bright++;
    }
    return bright <= 0.01 * lit;
  });
}

/**
 * explainPage({ reference, student, failing: Set, singles: [{ entry, images, fails: Set }], drawSet(entries) ->
 * Promise<images | null> }) -> { set: [entry], alternatives: [[entry]], verdict: 'explained' |
 * 'part' | 'none', residual, difference, drawn }. `alternatives`: the set with each member's
 * look-alikes (entries drawing the same images) in its place.
 */
export async function explainPage({ reference, student, failing, singles, drawSet }) {
  const names = Object.keys(student);
  const failingNames = names.filter((n) => failing.has(n));
  let set = [];
  let images = reference;
  let scenesNow = sceneDistances(reference, student, names);
  let current = sum(scenesNow);
  let drawn = 0;
  const pool = singles.filter((s) => s.images);
  const difference = residuals(reference, student, names);
  while (set.length < MAX_SET && !(set.length && explains(residuals(images, student, names), difference, failing))) {
    const open = pool.filter((s) => !set.includes(s.entry) && canCombine([...set, s.entry]));
    const byPrediction = open
      .map((s) => ({ s, predicted: predictedDistance(images, s.images, reference, student, names) }))
      .sort((a, b) => a.predicted - b.predicted)
      .slice(0, BEAM);
    // Changes that overlap (a mirror and a per-vertex reflection) predict badly; so the entries
    // failing just the scenes the set's render still differs on are drawn too, the fewest first.
    const left = new Set(names.filter((n) => !compareImages(images[n], student[n]).pass));
    const byScenes = set.length
      ? open
          .filter((s) => s.fails?.size && [...s.fails].every((n) => left.has(n)) && !byPrediction.some((c) => c.s === s))
          .sort((a, b) => Math.abs(a.fails.size - left.size) - Math.abs(b.fails.size - left.size))
          .slice(0, BEAM)
          .map((s) => ({ s }))
      : [];
    const ranked = [...byPrediction, ...byScenes];
    let best = null;
    for (const { s } of ranked) {
      const entries = [...set, s.entry];
      const got = set.length ? await drawSet(entries) : s.images;
      if (set.length) drawn++;
      if (!got) continue;
      const per = sceneDistances(got, student, names);
      const d = sum(per);
      if (noWorse(per, scenesNow, student, names) && (!best || d < best.d)) best = { entries, images: got, d, per };
    }
    if (!best || best.d > IMPROVE * current) break;
    ({ entries: set, images, d: current, per: scenesNow } = best);
  }
  if (!set.length) return { set, alternatives: [], verdict: 'none', residual: difference, difference, drawn, images };
  const residual = residuals(images, student, names);
  const closer = total(residual, names) < total(difference, names);
  const verdict = !closer
    ? 'none'
    : explains(residual, difference, failing)
      ? 'explained'
      : isPart(residual, difference, failingNames) && !set.some((m) => blank(pool.find((s) => s.entry === m).images, reference))
        ? 'part'
        : 'none';
  return { set, alternatives: alternativesOf(set, pool), verdict, residual, difference, drawn, images };
}

// Look-alikes: entries whose own renders match a member's on every scene within the metric.
function alternativesOf(set, pool) {
  const options = set.map((entry) => {
    const own = pool.find((s) => s.entry === entry);
    const names = Object.keys(own.images);
    const near = (s) =>
      names.every(
        (n) => l1(own.images[n].data, s.images[n].data, own.images[n].width, own.images[n].height) < SAME_L1 * own.images[n].data.length,
      );
    const same = pool.filter((s) => s.entry !== entry && near(s) && names.every((n) => compareImages(own.images[n], s.images[n]).pass));
    return [entry, ...same.map((s) => s.entry)];
  });
  return options.reduce((acc, opts) => acc.flatMap((a) => opts.map((o) => [...a, o])), [[]]).slice(0, 4);
}

export { PIXEL_THRESHOLD };
