// Comparing a page's 8-bit snapshot with a reference, pixel by pixel, on a mask of the pixels
// both are meant to agree on. The lesson tests (handout §3-§5) assert the worst difference in
// 8-bit steps (LSB); the continuous error tells how close the page is to the float64 value
// before its own rounding, which is what to watch when the bound is tight.
//
// Images: { width, height, data } with RGBA bytes (pngjs / decodePng). References: a
// Float64Array of width*height*3 values on the 0..255 scale (fractional allowed).

/** RGBA bytes -> Float64Array of RGB values (0..255), to compare two snapshots. */
export function rgbValues({ width, height, data }) {
  const values = new Float64Array(width * height * 3);
  for (let i = 0; i < width * height; i++) for (let c = 0; c < 3; c++) values[3 * i + c] = data[4 * i + c];
  return values;
}

/**
 * The pixels whose whole (2 radius + 1)^2 neighbourhood is set in `mask`: removes silhouette
 * pixels, whose multisampled colour blends the object with what lies behind it.
 */
export function erode(mask, width, height, radius = 1) {
  const out = new Uint8Array(width * height);
  for (let y = radius; y < height - radius; y++) {
    for (let x = radius; x < width - radius; x++) {
      let all = 1;
      for (let dy = -radius; dy <= radius && all; dy++) {
        for (let dx = -radius; dx <= radius; dx++) {
          if (!mask[(y + dy) * width + x + dx]) {
            all = 0;
            break;
          }
        }
      }
      out[y * width + x] = all;
    }
  }
  return out;
}

/**
 * Differences between `actual` (RGBA bytes) and `reference` (0..255 values) on `mask`.
 * lsb = |actual byte - round(reference)|, per channel; error = |actual byte - reference|.
 * @returns {{count: number, maxLsb: number, meanLsb: number, maxError: number, meanError: number,
 *   atOne: number, overOne: number, worst: null | {x: number, y: number, actual: number[], reference: number[]}}}
 *   counts are pixels; means are over pixel channels; atOne / overOne = pixels whose worst
 *   channel is exactly 1 / more than 1 LSB off
 */
export function compareOnMask(actual, reference, mask) {
  const { width, height, data } = actual;
  if (reference.length !== width * height * 3) throw new Error('image-diff: reference size does not match the image');
  let count = 0,
    maxLsb = 0,
    sumLsb = 0,
    maxError = 0,
    sumError = 0,
    atOne = 0,
    overOne = 0,
    worst = null;
  for (let i = 0; i < width * height; i++) {
    if (!mask[i]) continue;
    count++;
    let pixelLsb = 0;
    for (let c = 0; c < 3; c++) {
      const a = data[4 * i + c];
      const r = reference[3 * i + c];
      const lsb = Math.abs(a - Math.round(r));
      const error = Math.abs(a - r);
      sumLsb += lsb;
      sumError += error;
      if (error > maxError) maxError = error;
      pixelLsb = Math.max(pixelLsb, lsb);
    }
    if (pixelLsb === 1) atOne++;
    if (pixelLsb > 1) overOne++;
    if (pixelLsb > maxLsb || worst === null) {
      maxLsb = Math.max(maxLsb, pixelLsb);
      worst = {
        x: i % width,
        y: Math.floor(i / width),
        actual: [data[4 * i], data[4 * i + 1], data[4 * i + 2]],
        reference: [reference[3 * i], reference[3 * i + 1], reference[3 * i + 2]].map((v) => Number(v.toFixed(3))),
      };
    }
  }
  const channels = Math.max(1, 3 * count);
  return { count, maxLsb, meanLsb: sumLsb / channels, maxError, meanError: sumError / channels, atOne, overOne, worst };
}

/** A one-line summary of compareOnMask's result for test diagnostics. */
export function describeDiff(d) {
  const where = d.worst ? `; worst at (${d.worst.x}, ${d.worst.y}): page ${d.worst.actual} vs reference ${d.worst.reference}` : '';
  return (
    `${d.count} pixels compared: max |diff| ${d.maxLsb} LSB, mean ${d.meanLsb.toFixed(4)} LSB, ` +
    `${d.atOne} pixels at 1 LSB, ${d.overOne} over; unrounded error max ${d.maxError.toFixed(3)}, mean ${d.meanError.toFixed(3)}${where}`
  );
}

/** RGBA bytes of reference values (rounded); pixels outside `mask` get `outside`. */
export function referenceImage(reference, mask, width, height, outside = [0, 0, 0]) {
  const data = Buffer.alloc(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    const rgb = mask[i] ? [0, 1, 2].map((c) => Math.round(Math.min(255, Math.max(0, reference[3 * i + c])))) : outside;
    data.set([...rgb, 255], 4 * i);
  }
  return { width, height, data };
}

/**
 * RGBA bytes showing where the page and the reference differ: outside the mask dark blue,
 * 0 LSB black, 1 LSB grey, more than 1 LSB red (brighter the larger).
 */
export function diffImage(actual, reference, mask) {
  const { width, height, data } = actual;
  const out = Buffer.alloc(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    let rgb = [0, 0, 64];
    if (mask[i]) {
      let lsb = 0;
      for (let c = 0; c < 3; c++) lsb = Math.max(lsb, Math.abs(data[4 * i + c] - Math.round(reference[3 * i + c])));
      rgb = lsb === 0 ? [0, 0, 0] : lsb === 1 ? [128, 128, 128] : [Math.min(255, 128 + 16 * lsb), 0, 0];
    }
    out.set([...rgb, 255], 4 * i);
  }
  return { width, height, data: out };
}

/**
 * Range of the reference on the mask, and the share of pixels saturated (>= 254.5 in a
 * channel): a scene that is flat or clipped to white compares little, so tests report it.
 */
export function rangeOnMask(reference, mask) {
  let min = Infinity,
    max = -Infinity,
    saturated = 0,
    count = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    count++;
    const rgb = [reference[3 * i], reference[3 * i + 1], reference[3 * i + 2]];
    min = Math.min(min, ...rgb);
    max = Math.max(max, ...rgb);
    if (rgb.some((v) => v >= 254.5)) saturated++;
  }
  return { min, max, saturated: count ? saturated / count : 0 };
}
