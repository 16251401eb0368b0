// The signature of a known mistake (the course's catalogue, drawn on the public scenes by the kit
// builder): which scenes it fails and how, in both comparisons' terms — per scene its share of
// pixels off and mean difference against the reference under the grading metric, the same under the
// comparison across renderers (blocks, the outline band skipped), and its difference from the
// reference averaged over a coarse grid of cells, the outline band left out as that comparison
// leaves it out. The hand-in page compares a failing page's own differences with these
// (lookalike-search.js), so the kit can say which mistakes a page looks like while holding neither
// the mistakes' code nor their images (the images would triple the kit's size).
import { compareImages } from './metric.js';
import { ACROSS_RENDERERS, compareAcrossRenderers, outlineBand } from './metric-across.js';

/** Pixels on a side of one cell of the grid. */
export const CELL = 16;

/**
 * Mean of (image - reference) per cell and channel over the pixels outside the outline band of
 * either image (outlineBand), cells row by row: Float32Array (0 for a cell of outline only).
 */
export function cellDiffs(reference, image) {
  const { width, height } = reference;
  const skip = outlineBand(reference, image);
  const cols = Math.ceil(width / CELL);
  const rows = Math.ceil(height / CELL);
  const sums = new Float32Array(cols * rows * 3);
  const counts = new Float32Array(cols * rows);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (skip[y * width + x]) continue;
      const cell = Math.floor(y / CELL) * cols + Math.floor(x / CELL);
      const p = (y * width + x) * 4;
      for (let c = 0; c < 3; c++) sums[cell * 3 + c] += image.data[p + c] - reference.data[p + c];
      counts[cell]++;
    }
  }
  return sums.map((sum, i) => (counts[Math.floor(i / 3)] ? sum / counts[Math.floor(i / 3)] : 0));
}

/**
 * Mean of (image - reference) in alpha over the pixels outside the outline band: what tells a page
 * that writes alpha 0 (read back black) from one that is merely black.
 */
export function alphaDiff(reference, image) {
  const skip = outlineBand(reference, image);
  let sum = 0;
  let count = 0;
  for (let p = 0; p < skip.length; p++) {
    if (skip[p]) continue;
    sum += image.data[p * 4 + 3] - reference.data[p * 4 + 3];
    count++;
  }
  return count ? sum / count : 0;
}

/** One scene of a page as lookalikes() reads it: { name, pass, cells, alpha } (no cells when it passes). */
export function checkedScene(name, pass, reference, image) {
  return pass ? { name, pass, cells: null } : { name, pass, cells: cellDiffs(reference, image), alpha: alphaDiff(reference, image) };
}

// A cell's mean (-255 to 255) in a signed byte: 8 × its signed square root, so the small
// differences of a subtle mistake keep a resolution of a fraction of a level.
const SCALE = 8;

/** Cells as text: each value a signed byte (8 × its signed square root), base64. */
export function encodeCells(cells) {
  const bytes = Uint8Array.from(
    cells,
    (v) => Math.max(-127, Math.min(127, Math.round(Math.sign(v) * Math.sqrt(Math.abs(v)) * SCALE))) & 0xff,
  );
  return btoa(String.fromCharCode(...bytes));
}

/** The cells encodeCells wrote. */
export function decodeCells(text) {
  return Float32Array.from(atob(text), (ch) => {
    const q = (ch.charCodeAt(0) << 24) >> 24;
    return Math.sign(q) * (q / SCALE) ** 2;
  });
}

const round = (x) => Number(x.toPrecision(4));

/**
 * One scene of a mistake's signature, its render `image` against the `reference`: { offShare,
 * meanDiff (the grading metric's), across: { offShare, meanDiff } (compareAcrossRenderers' under
 * `acrossLimits`, its lesson's: acrossRenderers), alpha (alphaDiff), cells (encodeCells of cellDiffs) }.
 */
export function signatureOf(reference, image, acrossLimits = ACROSS_RENDERERS) {
  const { offShare, meanDiff } = compareImages(reference, image);
  const across = compareAcrossRenderers(reference, image, acrossLimits);
  return {
    offShare: round(offShare),
    meanDiff: round(meanDiff),
    across: { offShare: round(across.offShare), meanDiff: round(across.meanDiff) },
    alpha: round(alphaDiff(reference, image)),
    cells: encodeCells(cellDiffs(reference, image)),
  };
}

/** How far a page's cells are from a mistake's, relative to the mistake's own: 0 the same. */
export function signatureDistance(mine, theirs) {
  let off = 0;
  let size = 0;
  for (const [name, cells] of Object.entries(theirs)) {
    for (let i = 0; i < cells.length; i++) {
      off += (mine[name][i] - cells[i]) ** 2;
      size += cells[i] ** 2;
    }
  }
  return size > 0 ? off / size : Infinity;
}

/** One page's entries of the kit's signatures file, cells decoded. */
export function decodeSignatures(entries = []) {
  return entries.map((e) => ({
    ...e,
    scenes: Object.fromEntries(Object.entries(e.scenes).map(([name, s]) => [name, { ...s, cells: decodeCells(s.cells) }])),
  }));
}
