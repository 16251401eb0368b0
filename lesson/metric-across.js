// The comparison with another renderer's references (README section "Grading metric"): the limits
// a render by another browser is held to, and the comparison that leaves out what renderers may
// do differently. Pure, as metric.js, so the grader and the hand-in page's self-check agree.
import { compareImages, nearestDiffs, pairMemo, CLEAR_RGB } from './metric.js';

// The grader's limits (metric.js) hold where the render and the reference come from one renderer
// with one setup (the grader draws both). A student's browser is another renderer, and the handout
// does not fix what it may do differently: multisampling on or off and its sample count (WebGL 2.0,
// section 5.2: antialias is a request), the texture level of detail and filter weights (OpenGL ES
// 3.0, section 3.8.10: approximate), a silhouette a pixel to either side. compareAcrossRenderers
// leaves those out by construction: it skips the band of pixels around the mesh's outline (where
// the clear colour meets the mesh, in either image) and compares the rest after a box filter over
// BLOCK×BLOCK pixels, which averages away edge coverage and sampler weights but keeps the shading a
// wrong formula changes. Its limits were calibrated with npm run calibrate on SwiftShader, llvmpipe
// and softpipe, each with and without multisampling (the grader's README, "Calibration across
// renderers").
export const ACROSS_RENDERERS = { pixelThreshold: 16, maxOffShare: 0.0013, maxMeanDiff: 2.0, across: true, block: 4 };
// The per-pixel rule's limits across renderers, which the page tests use for the Firefox
// scenes at 512x512; the self-check uses ACROSS_RENDERERS.
export const OTHER_RENDERER_LIMITS = { maxOffShare: 0.015, maxMeanDiff: 1.0 };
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
// the cells, the alpha): it is found once a pair.
const bands = pairMemo();

/** 1 per pixel of the outline band of either image (what compareAcrossRenderers skips), else 0; not to be changed. */
export function outlineBand(reference, actual) {
  return bands(reference, actual, () => {
    const skip = new Uint8Array(reference.width * reference.height);
    outline(reference, skip);
    outline(actual, skip);
    return skip;
  });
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
