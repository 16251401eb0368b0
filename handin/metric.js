// How close a student's render is to the reference render of the same scene (README section
// "Grading metric"). Pure: RGBA pixel arrays in, numbers out, so the grader (Node) and the
// hand-in page's self-check (browser) score alike.
//
// Per pixel, the colour difference is the largest of the three channel differences, in 0..255.
// Anti-aliased edges move by a pixel when a shader's arithmetic changes in the last bits, so
// each pixel is compared with the best-matching pixel in the 3×3 neighbourhood of the other
// image, in both directions (reference -> student and student -> reference), and the larger of
// the two is kept: a missing thin feature is caught one way, an extra one the other way.

// Tuned on the solution, three equivalent rewrites of it and eight wrong variants
// (tests/course/grade.test.js; the numbers are in course/grade/README.md): rewrites such as
// normalize() for inversesqrt() or a hand-written reflect() leave at most 0.003% of pixels off
// and a mean difference of 0.001, while every wrong variant puts 0.8% or more of the pixels
// off in the scenes meant to catch it. The limits sit between, with a wide margin each way.

// A pixel is "off" when its difference exceeds this (0..255).
export const PIXEL_THRESHOLD = 8;
// A scene passes when at most this share of its pixels is off (0.1%)...
export const MAX_OFF_SHARE = 0.001;
// ...and the mean difference over all its pixels is at most this (0..255).
export const MAX_MEAN_DIFF = 0.5;

// Those limits hold where the render and the reference come from one renderer (the grader draws
// both). A student's browser is another renderer: its texture filtering picks other mip levels
// and weights (the OpenGL ES 3.0 spec leaves level-of-detail approximate, section 3.8.10), and
// the lessons' mirror and bump maps magnify that. Calibrated on Firefox ESR 153 (llvmpipe)
// against Chromium 156 (SwiftShader) references with npm run calibrate (course/grade/README.md,
// "Calibration"): correct pages up to 0.63% off and mean 0.54, wrong variants from 4.4% and 1.7
// in the scenes meant to catch them. These limits sit between, about 2x from each side.
export const OTHER_RENDERER_LIMITS = { maxOffShare: 0.015, maxMeanDiff: 1.0 };

/** The limits for a render by `renderer` against references made by `referenceRenderer` (WebGL RENDERER strings). */
export function limitsFor(referenceRenderer, renderer) {
  return referenceRenderer && renderer === referenceRenderer ? {} : OTHER_RENDERER_LIMITS;
}

/** Channel-wise max difference between pixel i of a and pixel j of b (RGB only). */
function pixelDiff(a, i, b, j) {
  return Math.max(Math.abs(a[i] - b[j]), Math.abs(a[i + 1] - b[j + 1]), Math.abs(a[i + 2] - b[j + 2]));
}

// For every pixel of `from`, the smallest difference to a pixel of `to` in its 3×3 neighbourhood.
function nearestDiffs(from, to, width, height, out) {
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 4;
      let best = pixelDiff(from, i, to, i);
      for (let dy = -1; dy <= 1 && best > 0; dy++) {
        const yy = y + dy;
        if (yy < 0 || yy >= height) continue;
        for (let dx = -1; dx <= 1 && best > 0; dx++) {
          const xx = x + dx;
          if (xx < 0 || xx >= width || (dx === 0 && dy === 0)) continue;
          const d = pixelDiff(from, i, to, (yy * width + xx) * 4);
          if (d < best) best = d;
        }
      }
      const p = y * width + x;
      if (best > out[p]) out[p] = best;
    }
  }
}

/**
 * Compares two images { width, height, data (RGBA) }. Returns
 * { pass, sizeMismatch, offShare, meanDiff, maxDiff, diffs (Uint8Array per pixel), reason }.
 * Different sizes are an explicit failure (pass false, reason says both sizes), never a throw.
 */
export function compareImages(reference, actual, limits = {}) {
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
