// How alike two sets of renders are, for the diagnosis's search and its decisions (the grader's
// README, "Diagnosis"): the sampled distances the search ranks by, the prediction of a set's render
// from its members' changes, and the tests a set's residual (what still differs from the
// student's renders) must meet to explain a page, or a part of it.
import { compareImages, pairMemo, CLEAR_RGB } from '../../lesson/metric.js';
import { pixelMap } from './pixel-map.js';
import { STRIDE } from './prediction.js';

export { predictedDistance } from './prediction.js';

/** Every failing scene: the residual at most RESIDUAL_OFF of the pixels off... */
export const RESIDUAL_OFF = 0.01;
/** ...and its mean at most RESIDUAL_SHARE of the student's mean difference from the solution. */
export const RESIDUAL_SHARE = 0.25;
/** Every passing scene: the set's render passes against the student's, within PASSING_FACTOR x the grading limit. */
export const PASSING_FACTOR = 3;
/** A part: the residual at most PART_SHARE of the difference, summed over the failing scenes and on each. */
export const PART_SHARE = 0.5;
// The ranking reads every STRIDE-th row and column (prediction.js); the decisions read every pixel.

// The search and its decisions ask for the distance of one pair of renders again and again (every
// step's ranking, each member's removal, the second start): it is summed once a pair.
const distances = pairMemo();

/** Sum of |a - b| over the sampled channels: alpha too (a page writing alpha 0 reads back black). */
export function l1(a, b, width, height) {
  return distances(a, b, () => sampledDistance(a, b, width, height));
}

function sampledDistance(a, b, width, height) {
  let sum = 0;
  for (let y = 0; y < height; y += STRIDE)
    for (let x = 0; x < width; x += STRIDE) {
      const i = (y * width + x) * 4;
      sum += Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) + Math.abs(a[i + 3] - b[i + 3]);
    }
  return sum;
}

// An entry's pixelMap, computed once for its images.
const maps = new WeakMap();
export function mapOf(s, reference) {
  if (!maps.has(s.images)) maps.set(s.images, pixelMap(s.images, reference));
  return maps.get(s.images);
}

export const sceneDistances = (images, student, names) =>
  names.map((n) => l1(images[n].data, student[n].data, student[n].width, student[n].height));
export const sum = (xs) => xs.reduce((a, b) => a + b, 0);

// Whether a step leaves no scene further from the student's than before (within NOISE per
// sampled channel and 5 %): a mistake the student made brings each scene closer or leaves it.
const NOISE = 0.05;
export const noWorse = (next, before, student, names) =>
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

export const total = (res, names) => names.reduce((s, n) => s + res[n].meanDiff, 0);

/**
 * What a render of a scene must be for its set to still be judged `verdict` or better, scene by
 * scene (explains() and isPart()'s conditions on one scene: necessary, not enough): (verdict) ->
 * (scene name, image) -> boolean, or null for 'none', which any set reaches.
 */
export function reachable({ student, difference, failing }) {
  const residual = (name, image) => compareImages(image, student[name]);
  const explained = (name, image) => {
    const r = residual(name, image);
    if (!failing.has(name)) return r.offShare <= PASSING_FACTOR * 0.001;
    return r.offShare <= RESIDUAL_OFF && r.meanDiff <= RESIDUAL_SHARE * difference[name].meanDiff;
  };
  // Explained implies a part's condition on a failing scene (RESIDUAL_SHARE < PART_SHARE); a part claims nothing of the others.
  const part = (name, image) => !failing.has(name) || residual(name, image).meanDiff <= PART_SHARE * difference[name].meanDiff;
  return (verdict) => ({ explained, part })[verdict] ?? null;
}

// A part: the residual at most PART_SHARE of the difference in sum and on every failing scene,
// and explained outright on at least one failing scene where the set's render shows the surface
// (what else differs is somewhere, not everywhere: a set that is only somewhat like the page
// everywhere is not named, nor one that matches only where both are black).
export const isPart = (residual, difference, names, images, reference) =>
  total(residual, names) <= PART_SHARE * total(difference, names) &&
  names.every((n) => residual[n].meanDiff <= PART_SHARE * difference[n].meanDiff) &&
  names.some((n) => residual[n].pass && !blankScene(images[n].data, reference[n].data));

// Whether a render shows nothing of the surface (black, or transparent: alpha 0).
export function blankScene(data, r) {
  let lit = 0;
  let bright = 0;
  for (let i = 0; i < data.length; i += 4 * STRIDE) {
    if (r[i] === CLEAR_RGB[0] && r[i + 1] === CLEAR_RGB[1] && r[i + 2] === CLEAR_RGB[2]) continue;
    lit++;
    if (data[i + 3] > 0 && Math.max(data[i], data[i + 1], data[i + 2]) > 8) bright++;
  }
  return bright <= 0.01 * lit;
}

// Whether an entry's renders show nothing of the surface on any scene: such an entry would
// explain a part of any dark page, so it is named only when it explains all of it.
export const blank = (images, reference) => Object.entries(images).every(([n, { data }]) => blankScene(data, reference[n].data));

// Share of a scene's surface (where the reference is not the clear colour) that may read back
// with an alpha below 1 before the renders count as masked by the alpha the page writes.
const MASKED_SHARE = 0.01;

/**
 * Whether `images` read back with the surface transparent on some scene: the page writes an alpha
 * below 1, so the canvas shows (and the snapshot holds) nothing of the colour it computed.
 */
export function masked(images, reference) {
  return Object.entries(images).some(([n, { data }]) => {
    const r = reference[n].data;
    let surface = 0;
    let clear = 0;
    for (let i = 0; i < data.length; i += 4 * STRIDE) {
      if (r[i] === CLEAR_RGB[0] && r[i + 1] === CLEAR_RGB[1] && r[i + 2] === CLEAR_RGB[2]) continue;
      surface++;
      if (data[i + 3] < 255) clear++;
    }
    return clear > MASKED_SHARE * surface;
  });
}
