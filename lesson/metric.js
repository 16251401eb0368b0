// How close a student's render is to the reference render of the same scene (README section
// "Grading metric"). Pure: RGBA pixel arrays in, numbers out, so the grader (Node) and the
// hand-in page's self-check (browser) score alike.
//
// Per pixel, the colour difference is the largest of the three channel differences, in 0..255.
// Anti-aliased edges move by a pixel when a shader's arithmetic changes in the last bits, so
// each pixel is compared with the best-matching pixel in the 3×3 neighbourhood of the other
// image, in both directions (reference -> student and student -> reference), and the larger of
// the two is kept: a missing thin feature is caught one way, an extra one the other way.

// Tuned on the solution, equivalent rewrites of it (normalize() for inversesqrt(), a
// hand-written reflect()) and wrong variants, which the grader's tests draw: the rewrites leave
// far fewer pixels off than the limits allow and every wrong variant far more in the scenes
// meant to catch it, with a wide margin each way (the figures: the grader's README, "Metric").

// A pixel is "off" when its difference exceeds this (0..255).
export const PIXEL_THRESHOLD = 8;
// A scene passes when at most this share of its pixels is off (0.1%)...
export const MAX_OFF_SHARE = 0.001;
// ...and the mean difference over all its pixels is at most this (0..255).
export const MAX_MEAN_DIFF = 0.5;

// The viewer's CLEAR_COLOR as bytes (#707080): what is not the mesh.
export const CLEAR_RGB = [0x70, 0x70, 0x80];

// For every pixel of `from`, the smallest difference to a pixel of `to` in its 3×3 neighbourhood
// (the channel-wise max difference, RGB only), kept in `out` where larger than what is there.
// The grader compares every render it draws, so this is its hottest loop: a neighbour is left as
// soon as one channel differs by as much as the best so far (its max is at least as large), and the
// search ends once the best is no larger than what `out` holds (the other direction's, on the
// second pass; 0, an exact match, on the first): the best only falls, so it could change nothing.
export function nearestDiffs(from, to, width, height, out) {
  for (let y = 0; y < height; y++) {
    const top = y > 0 ? y - 1 : 0;
    const bottom = y < height - 1 ? y + 1 : height - 1;
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      const i = p * 4;
      const r = from[i];
      const g = from[i + 1];
      const b = from[i + 2];
      const floor = out[p];
      let best = Math.max(Math.abs(r - to[i]), Math.abs(g - to[i + 1]), Math.abs(b - to[i + 2]));
      if (best <= floor) continue;
      const left = x > 0 ? x - 1 : 0;
      const right = x < width - 1 ? x + 1 : width - 1;
      for (let yy = top; yy <= bottom && best > floor; yy++) {
        for (let xx = left; xx <= right; xx++) {
          const j = (yy * width + xx) * 4;
          const dr = Math.abs(r - to[j]);
          if (dr >= best) continue;
          const dg = Math.abs(g - to[j + 1]);
          if (dg >= best) continue;
          const db = Math.abs(b - to[j + 2]);
          if (db >= best) continue;
          best = Math.max(dr, dg, db);
          if (best <= floor) break;
        }
      }
      if (best > floor) out[p] = best;
    }
  }
}

/**
 * Compares two images { width, height, data (RGBA) }. Returns
 * { pass, sizeMismatch, offShare, meanDiff, maxDiff, diffs (Uint8Array per pixel), reason }.
 * Different sizes are an explicit failure (pass false, reason says both sizes), never a throw.
 */
export function compareImages(reference, actual, limits = {}) {
  // The grader compares one pair of images more than once (a page's grade, then its diagnosis's
  // difference and residuals): with the grading limits, a pair's comparison is made once. Images
  // are never changed once drawn or decoded, nor a comparison once returned.
  if (Object.keys(limits).length > 0) return compare(reference, actual, limits);
  return comparisons(reference, actual, () => compare(reference, actual, limits));
}

/**
 * A memo of what is made from a pair of images, (a, b, make) -> make()'s value, made once a pair
 * (in that order) and forgotten with either image. Images are never changed once drawn or decoded.
 */
export function pairMemo() {
  const byFirst = new WeakMap();
  return (a, b, make) => {
    let bySecond = byFirst.get(a);
    if (!bySecond) byFirst.set(a, (bySecond = new WeakMap()));
    let value = bySecond.get(b);
    if (value === undefined) bySecond.set(b, (value = make()));
    return value;
  };
}

const comparisons = pairMemo();

function compare(reference, actual, limits) {
  const { pixelThreshold = PIXEL_THRESHOLD, maxOffShare = MAX_OFF_SHARE, maxMeanDiff = MAX_MEAN_DIFF } = limits;
  const { width, height } = reference;
  if (actual.width !== width || actual.height !== height) {
    return {
      pass: false,
      sizeMismatch: true,
      offShare: 1,
      meanDiff: 255,
      maxDiff: 255,
      diffs: null,
      reason: `image size ${actual.width}x${actual.height} differs from the reference's ${width}x${height}`,
    };
  }
  const diffs = new Uint8Array(width * height);
  nearestDiffs(reference.data, actual.data, width, height, diffs);
  nearestDiffs(actual.data, reference.data, width, height, diffs);
  let off = 0;
  let sum = 0;
  let maxDiff = 0;
  for (const d of diffs) {
    if (d > pixelThreshold) off++;
    sum += d;
    if (d > maxDiff) maxDiff = d;
  }
  const offShare = off / diffs.length;
  const meanDiff = sum / diffs.length;
  const pass = offShare <= maxOffShare && meanDiff <= maxMeanDiff;
  const reason = pass
    ? ''
    : `${(100 * offShare).toFixed(2)}% of pixels off by more than ${pixelThreshold}, mean difference ${meanDiff.toFixed(2)}`;
  return { pass, sizeMismatch: false, offShare, meanDiff, maxDiff, diffs, reason };
}

/**
 * A picture of the differences for the report: the reference dimmed to grey, with off pixels in
 * red (brighter = larger) so a student sees where the render is wrong. RGBA, same size.
 */
export function diffImage(reference, diffs, pixelThreshold = PIXEL_THRESHOLD) {
  const { width, height, data } = reference;
  const out = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; p++) {
    const i = p * 4;
    const grey = Math.round((0.299 * data[i] + 0.587 * data[i + 1] + 0.114 * data[i + 2]) * 0.35);
    const d = diffs ? diffs[p] : 255;
    const off = d > pixelThreshold;
    const lift = !off && d > 0 ? 40 : 0;
    out[i] = off ? 128 + Math.min(127, d) : grey + lift;
    out[i + 1] = off ? 0 : grey + lift;
    out[i + 2] = off ? 0 : grey;
    out[i + 3] = 255;
  }
  return { width, height, data: out };
}
