// Error heatmaps of the accuracy report: per pixel, the worst channel's distance in 8-bit steps
// (LSB) between the page and the rounded float64 reference, on a ramp a reader can tell apart at
// a glance: 0 LSB dark blue, 1 LSB mid violet, 2 red, 3 orange, 4 LSB or more near white.
// Pixels not compared show the page's own picture in grey at a sixth of its brightness, so the
// object stays recognisable without being mistaken for a compared pixel.
//
// A strip under the image is the legend: the five swatches, 0, 1, 2, 3, >= 4 LSB, left to right.

export const RAMP = [
  [20, 34, 90],
  [150, 90, 200],
  [225, 70, 60],
  [250, 160, 40],
  [255, 255, 220],
];
const LEGEND_HEIGHT = 12;

/** Worst-channel LSB distance per pixel (-1 where not compared). */
export function lsbMap(actual, reference, mask) {
  const { width, height, data } = actual;
  const out = new Int16Array(width * height).fill(-1);
  for (let i = 0; i < width * height; i++) {
    if (!mask[i]) continue;
    let worst = 0;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(data[4 * i + c] - Math.round(reference[3 * i + c])));
    out[i] = worst;
  }
  return out;
}

/**
 * RGBA image { width, height + legend, data } of the heatmap.
 * @param {{width: number, height: number, data: Uint8Array}} actual the page's RGBA bytes
 * @param {Float64Array} reference 0..255 values, 3 per pixel
 * @param {Uint8Array} mask pixels compared
 */
export function heatmapImage(actual, reference, mask) {
  const { width, height } = actual;
  const lsb = lsbMap(actual, reference, mask);
  const out = new Uint8Array(width * (height + LEGEND_HEIGHT) * 4);
  for (let i = 0; i < width * height; i++) {
    const rgb =
      lsb[i] < 0
        ? Array(3).fill(Math.round((actual.data[4 * i] + actual.data[4 * i + 1] + actual.data[4 * i + 2]) / 18))
        : RAMP[Math.min(RAMP.length - 1, lsb[i])];
    out.set([...rgb, 255], 4 * i);
  }
  for (let y = height; y < height + LEGEND_HEIGHT; y++) {
    for (let x = 0; x < width; x++) {
      const swatch = Math.min(RAMP.length - 1, Math.floor((x * RAMP.length) / width));
      const gap = (x * RAMP.length) % width < RAMP.length; // a dark line between swatches
      out.set([...(gap ? [0, 0, 0] : RAMP[swatch]), 255], 4 * (y * width + x));
    }
  }
  return { width, height: height + LEGEND_HEIGHT, data: out };
}
