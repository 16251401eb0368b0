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

// Those limits hold where the render and the reference come from one renderer with one setup
// (the grader draws both). A student's browser is another renderer, and the handout does not fix
// what it may do differently: multisampling on or off and its sample count (WebGL 2.0, section
// 5.2: antialias is a request), the texture level of detail and filter weights (OpenGL ES 3.0,
// section 3.8.10: approximate), a silhouette a pixel to either side. compareAcrossRenderers
// leaves those out by construction: it skips the band of pixels around the mesh's outline
// (where the clear colour meets the mesh, in either image) and compares the rest after a box
// filter over BLOCK×BLOCK pixels, which averages away edge coverage and sampler weights but
// keeps the shading a wrong formula changes. Its limits were calibrated with npm run calibrate
// on SwiftShader, llvmpipe and softpipe, each with and without multisampling (the grader's
// README, "Calibration across renderers").
export const ACROSS_RENDERERS = { pixelThreshold: 16, maxOffShare: 0.0013, maxMeanDiff: 2.0, across: true, block: 4 };
// The per-pixel rule's limits across renderers, which the page tests use for the Firefox
// scenes at 512x512; the self-check uses ACROSS_RENDERERS.
export const OTHER_RENDERER_LIMITS = { maxOffShare: 0.015, maxMeanDiff: 1.0 };
// The viewer's CLEAR_COLOR as bytes (#707080): what is not the mesh.
export const CLEAR_RGB = [0x70, 0x70, 0x80];
/** Pixels on each side of the outline that compareAcrossRenderers skips. */
export const OUTLINE_RADIUS = 2;
/** Side of the box filter of compareAcrossRenderers, in pixels. */
export const BLOCK = ACROSS_RENDERERS.block;
// A bump-mapped highlight sparkles at the scale of a pixel: glints whose place and brightness
// follow the level of detail the normal map and the texture are read at, which renderers choose
// differently (OpenGL ES 3.0, section 3.8.10, leaves it approximate; a GPU may take the nearest mip
// level rather than blend two, as Mesa llvmpipe does with LP_PERF=no_mip_linear). A block of 4×4
// pixels holds one or two glints, so one that moved changes its mean by more than the threshold;
// normalMapping's scenes are compared over 8×8 blocks, where it averages out, and its mistakes,
// which move or recolour whole regions, still fail by far (the grader's README, "Calibration
// across renderers").
export const LESSON_BLOCKS = { normalMapping: 8 };

/** The limits of compareAcrossRenderers for a scene of `lesson` ('phong', ...). */
export function acrossRenderers(lesson) {
  return LESSON_BLOCKS[lesson] ? { ...ACROSS_RENDERERS, block: LESSON_BLOCKS[lesson] } : ACROSS_RENDERERS;
}

/**
 * The limits for a render of a scene of `lesson` by `renderer` against references made by
 * `referenceRenderer` (WebGL RENDERER strings): the grader's ({}) on the references' renderer with
 * multisampling as they were drawn, acrossRenderers(lesson) (for compareAcrossRenderers) otherwise.
 */
export function limitsFor(referenceRenderer, renderer, { antialias = true, lesson } = {}) {
  return referenceRenderer && renderer === referenceRenderer && antialias ? {} : acrossRenderers(lesson);
}

/** compareImages, or compareAcrossRenderers when `limits` say `across` (limitsFor). */
export function compareFor(reference, actual, limits = {}) {
  return limits.across ? compareAcrossRenderers(reference, actual, limits) : compareImages(reference, actual, limits);
}

// For every pixel of `from`, the smallest difference to a pixel of `to` in its 3×3 neighbourhood
// (the channel-wise max difference, RGB only), kept in `out` where larger than what is there.
// The grader compares every render it draws, so this is its hottest loop: a neighbour is left as
// soon as one channel differs by as much as the best so far (its max can only be larger), and the
// search ends at an exact match.
function nearestDiffs(from, to, width, height, out) {
  for (let y = 0; y < height; y++) {
    const top = y > 0 ? y - 1 : 0;
    const bottom = y < height - 1 ? y + 1 : height - 1;
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      const i = p * 4;
      const r = from[i];
      const g = from[i + 1];
      const b = from[i + 2];
      let best = Math.max(Math.abs(r - to[i]), Math.abs(g - to[i + 1]), Math.abs(b - to[i + 2]));
      const left = x > 0 ? x - 1 : 0;
      const right = x < width - 1 ? x + 1 : width - 1;
      for (let yy = top; yy <= bottom && best > 0; yy++) {
        for (let xx = left; xx <= right; xx++) {
          const j = (yy * width + xx) * 4;
          const dr = Math.abs(r - to[j]);
          if (dr >= best) continue;
          const dg = Math.abs(g - to[j + 1]);
          if (dg >= best) continue;
          const db = Math.abs(b - to[j + 2]);
          if (db >= best) continue;
          best = Math.max(dr, dg, db);
          if (best === 0) break;
        }
      }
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
  // The grader compares one pair of images more than once (a page's grade, then its diagnosis's
  // difference and residuals): with the grading limits, a pair's comparison is made once. Images
  // are never changed once drawn or decoded, nor a comparison once returned.
  if (Object.keys(limits).length > 0) return compare(reference, actual, limits);
  let byActual = comparisons.get(reference);
  if (!byActual) comparisons.set(reference, (byActual = new WeakMap()));
  let result = byActual.get(actual);
  if (!result) byActual.set(actual, (result = compare(reference, actual, limits)));
  return result;
}

const comparisons = new WeakMap();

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

// 1 where a pixel lies within OUTLINE_RADIUS of both a clear-colour pixel and a mesh pixel.
function outline({ width, height, data }, out) {
  const isClear = (p) => Math.max(...[0, 1, 2].map((c) => Math.abs(data[p * 4 + c] - CLEAR_RGB[c]))) <= 2;
  const r = OUTLINE_RADIUS;
  const clear = Uint8Array.from({ length: width * height }, (_, p) => (isClear(p) ? 1 : 2));
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      let seen = 0;
      for (let yy = Math.max(0, y - r); yy <= Math.min(height - 1, y + r) && seen !== 3; yy++)
        for (let xx = Math.max(0, x - r); xx <= Math.min(width - 1, x + r); xx++) seen |= clear[yy * width + xx];
      if (seen === 3) out[y * width + x] = 1;
    }
  }
}

// A signature reads the band of one pair of images three times (the comparison across renderers,
// the cells, the alpha): it is found once a pair. Images are never changed once drawn or decoded.
const bands = new WeakMap();

/** 1 per pixel of the outline band of either image (what compareAcrossRenderers skips), else 0; not to be changed. */
export function outlineBand(reference, actual) {
  let byActual = bands.get(reference);
  if (!byActual) bands.set(reference, (byActual = new WeakMap()));
  let skip = byActual.get(actual);
  if (!skip) {
    skip = new Uint8Array(reference.width * reference.height);
    outline(reference, skip);
    outline(actual, skip);
    byActual.set(actual, skip);
  }
  return skip;
}

// The block×block box filter of an image: RGBA floats, one pixel a block.
function boxFilter({ width, height, data }, block) {
  const w = Math.floor(width / block);
  const h = Math.floor(height / block);
  const out = new Float32Array(w * h * 4);
  for (let y = 0; y < h * block; y++) {
    for (let x = 0; x < w * block; x++) {
      const i = (y * width + x) * 4;
      const o = (Math.floor(y / block) * w + Math.floor(x / block)) * 4;
      for (let c = 0; c < 3; c++) out[o + c] += data[i + c] / (block * block);
    }
  }
  return out;
}

/**
 * The self-check's comparison with another renderer's references (see ACROSS_RENDERERS): the
 * outline band skipped, both images box-filtered over blocks of `limits.block` pixels a side, then the 3×3
 * best-match difference of compareImages on the blocks. Returns compareImages' fields; offShare
 * and meanDiff are over the blocks, `diffs` per pixel (a block's difference on its pixels, 0 on
 * the outline) for diffImage.
 */
export function compareAcrossRenderers(reference, actual, limits = ACROSS_RENDERERS) {
  const { width, height } = reference;
  if (actual.width !== width || actual.height !== height) return compareImages(reference, actual, limits);
  const { pixelThreshold, maxOffShare, maxMeanDiff, block } = { ...ACROSS_RENDERERS, ...limits };
  const skip = outlineBand(reference, actual);
  const w = Math.floor(width / block);
  const h = Math.floor(height / block);
  const skipBlock = new Uint8Array(w * h);
  for (let y = 0; y < h * block; y++)
    for (let x = 0; x < w * block; x++) if (skip[y * width + x]) skipBlock[Math.floor(y / block) * w + Math.floor(x / block)] = 1;
  const blockDiffs = new Float32Array(w * h);
  const a = boxFilter(reference, block);
  const b = boxFilter(actual, block);
  nearestDiffs(a, b, w, h, blockDiffs);
  nearestDiffs(b, a, w, h, blockDiffs);
  let off = 0;
  let sum = 0;
  let maxDiff = 0;
  for (let p = 0; p < w * h; p++) {
    if (skipBlock[p]) blockDiffs[p] = 0;
    const d = blockDiffs[p];
    if (d > pixelThreshold) off++;
    sum += d;
    maxDiff = Math.max(maxDiff, d);
  }
  const diffs = new Uint8Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const q = Math.min(h - 1, Math.floor(y / block)) * w + Math.min(w - 1, Math.floor(x / block));
      diffs[y * width + x] = skip[y * width + x] ? 0 : Math.round(blockDiffs[q]);
    }
  const offShare = off / (w * h);
  const meanDiff = sum / (w * h);
  const pass = offShare <= maxOffShare && meanDiff <= maxMeanDiff;
  const reason = pass
    ? ''
    : `${(100 * offShare).toFixed(2)}% of ${block}x${block} blocks off by more than ${pixelThreshold}, mean difference ${meanDiff.toFixed(2)}`;
  return { pass, sizeMismatch: false, offShare, meanDiff, maxDiff, diffs, reason };
}
