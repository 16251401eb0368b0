// The signature of a known mistake (the course's catalogue, drawn on the public scenes by the kit
// builder): which scenes it fails and how — per scene its share of pixels off and mean difference
// against the reference (the grading metric's), and its difference from the reference averaged over a
// coarse grid of cells. The hand-in page compares a failing page's own differences with these, so
// the kit can say which mistake a page looks like while holding neither the mistakes' code nor
// their images (the images would triple the kit's size).
import { MAX_OFF_SHARE, MAX_MEAN_DIFF } from './metric.js';

/** Pixels on a side of one cell of the grid. */
export const CELL = 16;

/**
 * Largest distance (signatureDistance) at which a page is said to look like a mistake: above a
 * mistake's distance to its own signature in the references' renderer and in another, below the
 * distance of two different mistakes failing the same scenes; two subtle mirror mistakes that
 * another renderer's texture filtering drowns stay out of reach there (measured on the
 * catalogue: the grader's README, "The self-check names it too").
 */
export const MAX_DISTANCE = 0.25;

const GRADER_LIMITS = { maxOffShare: MAX_OFF_SHARE, maxMeanDiff: MAX_MEAN_DIFF };

/** Mean of (image - reference) per cell and channel, cells row by row: Float32Array. */
export function cellDiffs(reference, image) {
  const { width, height } = reference;
  const cols = Math.ceil(width / CELL);
  const rows = Math.ceil(height / CELL);
  const sums = new Float32Array(cols * rows * 3);
  const counts = new Float32Array(cols * rows);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const cell = Math.floor(y / CELL) * cols + Math.floor(x / CELL);
      const p = (y * width + x) * 4;
      for (let c = 0; c < 3; c++) sums[cell * 3 + c] += image.data[p + c] - reference.data[p + c];
      counts[cell]++;
    }
  }
  return sums.map((sum, i) => sum / counts[Math.floor(i / 3)]);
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

const failsUnder = (s, limits) => s.offShare > limits.maxOffShare || s.meanDiff > limits.maxMeanDiff;

/** One page's entries of the kit's signatures file, cells decoded. */
export function decodeSignatures(entries = []) {
  return entries.map((e) => ({
    ...e,
    scenes: Object.fromEntries(Object.entries(e.scenes).map(([name, s]) => [name, { ...s, cells: decodeCells(s.cells) }])),
  }));
}

/**
 * The mistakes a failing page looks like. `entries`: decodeSignatures() of the page's;
 * `results`: the page's scenes, [{ name, pass, cells }] (cells: cellDiffs of the page's render,
 * for the failing ones); `limits` those the page's scenes were judged by (limitsFor;
 * the grader's where missing). A mistake is a candidate when every scene the page fails shows it
 * at all (it fails there under the grader's limits) and every scene it fails under `limits` the
 * page fails too. Returns the candidates within MAX_DISTANCE on the failing scenes, closest first
 * (each with its `distance`), or null when the page fails nothing or a failing scene has no render.
 */
export function lookalikes({ entries, results, limits = {} }) {
  const strict = GRADER_LIMITS;
  limits = { ...GRADER_LIMITS, ...limits };
  const failing = results.filter((r) => !r.pass);
  if (!failing.length || failing.some((r) => !r.cells)) return null;
  const failed = new Set(failing.map((r) => r.name));
  const found = [];
  for (const entry of entries) {
    const scenes = Object.entries(entry.scenes);
    if (![...failed].every((name) => entry.scenes[name] && failsUnder(entry.scenes[name], strict))) continue;
    if (scenes.some(([name, s]) => failsUnder(s, limits) && !failed.has(name))) continue;
    const theirs = Object.fromEntries(failing.map((r) => [r.name, entry.scenes[r.name].cells]));
    const distance = signatureDistance(Object.fromEntries(failing.map((r) => [r.name, r.cells])), theirs);
    if (distance <= MAX_DISTANCE) found.push({ entry, distance });
  }
  return found.sort((a, b) => a.distance - b.distance).map((f) => ({ ...f.entry, distance: f.distance }));
}

/** What the hand-in page says of lookalikes(): [{ es, en }] lines, or [] when it says nothing. */
export function lookalikeLines(found) {
  if (!found) return [];
  if (!found.length)
    return [{ es: 'No se parece a ningún error conocido del catálogo.', en: 'It looks like no known mistake of the catalogue.' }];
  const names = (quote, or) => found.map((m) => quote(m.name)).join(or);
  return [
    {
      es: `Parece un error conocido: ${names((n) => `«${n.es}»`, ' o ')}.`,
      en: `Looks like a known mistake: ${names((n) => `“${n.en}”`, ' or ')}.`,
    },
    ...found.map((m) => ({ es: m.what.es, en: m.what.en })),
  ];
}
