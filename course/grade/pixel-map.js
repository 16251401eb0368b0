// Mistakes made on the output alone (the encoding missed or done twice, the exposure left out):
// their renders are a function of the solution's, pixel by pixel, so what they do to any render is
// known without drawing it. Such an entry composes with another exactly: the other's render, mapped.
// That is how the search predicts a pair whose members, alone, each move away from the student's
// (a texture not decoded and an output not encoded: one brighter, one darker, together close).
import { CLEAR_RGB } from '../../lesson/metric.js';

// Every STRIDE-th row and column is read (as the search's ranking reads them).
const STRIDE = 2;
// A value's renders may spread by this much (rounding of the encoding), on all but STRAY of the
// pixels changed.
const SPREAD = 3;
const STRAY = 0.05;

const isClear = (d, i) => d[i] === CLEAR_RGB[0] && d[i + 1] === CLEAR_RGB[1] && d[i + 2] === CLEAR_RGB[2];

/**
 * The per-channel table [r, g, b] (each 256 values) that maps `reference`'s renders to `images`,
 * or null when `images` are not a function of the reference's pixels, or are the reference's.
 * Each value maps to its commonest image (the median): pixels the lesson's material does not draw
 * (the axes) and the edges blended with the background stay as they were, and are left out of
 * the check, which reads the pixels the entry changes.
 */
export function pixelMap(images, reference) {
  const hist = [0, 1, 2].map(() => new Uint32Array(256 * 256));
  const each = (visit) => {
    for (const [n, { data }] of Object.entries(images)) {
      const r = reference[n].data;
      const { width, height } = reference[n];
      for (let y = 0; y < height; y += STRIDE)
        for (let x = 0; x < width; x += STRIDE) {
          const i = (y * width + x) * 4;
          if (isClear(r, i)) continue;
          for (let c = 0; c < 3; c++) visit(c, r[i + c], data[i + c]);
        }
    }
  };
  each((c, from, to) => hist[c][from * 256 + to]++);
  const table = hist.map((h) => fill(Array.from({ length: 256 }, (_, v) => median(h.subarray(v * 256, v * 256 + 256)))));
  let changed = 0;
  let stray = 0;
  each((c, from, to) => {
    if (from === to) return;
    changed++;
    if (Math.abs(table[c][from] - to) > SPREAD) stray++;
  });
  return changed && stray <= STRAY * changed ? table : null;
}

// The median of a histogram of 256 values, or NaN when it is empty.
function median(h) {
  let total = 0;
  for (const n of h) total += n;
  if (!total) return NaN;
  let seen = 0;
  for (let v = 0; v < 256; v++) {
    seen += h[v];
    if (2 * seen >= total) return v;
  }
  return NaN;
}

// Values no pixel had: linear between the nearest known ones, the ends held.
function fill(values) {
  const known = [...values.keys()].filter((i) => !Number.isNaN(values[i]));
  if (!known.length) return values.map((_, i) => i);
  return values.map((v, i) => {
    if (!Number.isNaN(v)) return v;
    const below = known.filter((k) => k < i).at(-1);
    const above = known.find((k) => k > i);
    if (below === undefined) return values[above];
    if (above === undefined) return values[below];
    return values[below] + ((values[above] - values[below]) * (i - below)) / (above - below);
  });
}
