// The float render targets the research page's geometry pass reads back, on the Node side: decoding,
// the coverage mask, per-pixel access and the NaN/Inf scan of the accuracy sweep (accuracy README).
//
// A pass arrives as { width, height, quantities, data: { name: base64 } }, each buffer RGBA
// Float32 (width * height * 4), rows top to bottom like a PNG snapshot. In the geometry
// quantities w = 1 marks a pixel whose nearest surface is a front face of the mesh.

/** base64 of little-endian Float32 bytes -> Float32Array (copied, so it is aligned). */
export function decodeFloat32(base64) {
  const bytes = Buffer.from(base64, 'base64');
  if (bytes.length % 16) throw new Error(`reference/float-pass: ${bytes.length} bytes is not a whole number of RGBA float pixels`);
  const out = new Float32Array(bytes.length / 4);
  new Uint8Array(out.buffer).set(bytes);
  return out;
}

// A quantity sent only at the covered pixels (the research page packs it so) back to the
// whole canvas: the clear value (0, 0, 0, 0) everywhere else, as the page read it.
function expand(compact, coverage) {
  const full = new Float32Array(coverage.length * 4);
  for (let i = 0, k = 0; i < coverage.length; i++) if (coverage[i]) full.set(compact.subarray(4 * k, 4 * ++k), 4 * i);
  return full;
}

/**
 * A pass result from the page -> { width, height, buffers: { name: Float32Array } }, the
 * `packed` quantities expanded over `coverage` (geometryPass's `covered` option).
 */
export function decodePass({ width, height, data, coverage = null, packed = [] }) {
  const mask = coverage ? new Uint8Array(Buffer.from(coverage, 'base64')) : null;
  if (packed.length && mask?.length !== width * height)
    throw new Error(`reference/float-pass: the coverage holds ${mask?.length ?? 0} pixels, expected ${width}x${height}`);
  const buffers = {};
  for (const [name, base64] of Object.entries(data)) {
    buffers[name] = decodeFloat32(base64);
    if (packed.includes(name)) buffers[name] = expand(buffers[name], mask);
    if (buffers[name].length !== width * height * 4) {
      throw new Error(`reference/float-pass: '${name}' holds ${buffers[name].length / 4} pixels, expected ${width}x${height}`);
    }
  }
  return { width, height, buffers };
}

/** 1 where the mesh's front faces cover the pixel (w = 1 in a geometry buffer). */
export function coverageMask({ width, height, buffers }) {
  const source = buffers.position ?? Object.entries(buffers).find(([name]) => name !== 'color')?.[1];
  if (!source) throw new Error('reference/float-pass: coverage needs a geometry quantity (position, normal, ...)');
  const mask = new Uint8Array(width * height);
  for (let i = 0; i < mask.length; i++) mask[i] = source[4 * i + 3] === 1 ? 1 : 0;
  return mask;
}

/** xyz of pixel i of an RGBA float buffer, as a float64 array. */
export const vec3At = (buffer, i) => [buffer[4 * i], buffer[4 * i + 1], buffer[4 * i + 2]];

/**
 * NaN and infinite components in each buffer, over the pixels of `mask` (all when omitted),
 * with the first few places for the message.
 * @returns {{ [name: string]: { nan: number, inf: number, pixels: number, first: {x: number, y: number, value: string[]}[] } }}
 *   nan/inf count components, pixels the pixels holding any
 */
export function nonFinite({ width, height, buffers }, mask = null, keep = 5) {
  const report = {};
  for (const [name, buffer] of Object.entries(buffers)) {
    const entry = { nan: 0, inf: 0, pixels: 0, first: [] };
    for (let i = 0; i < width * height; i++) {
      if (mask && !mask[i]) continue;
      let bad = false;
      for (let c = 0; c < 4; c++) {
        const x = buffer[4 * i + c];
        if (Number.isNaN(x)) {
          entry.nan++;
          bad = true;
        } else if (!Number.isFinite(x)) {
          entry.inf++;
          bad = true;
        }
      }
      if (!bad) continue;
      entry.pixels++;
      // As strings: JSON (test messages) would print NaN and Infinity as null.
      if (entry.first.length < keep)
        entry.first.push({ x: i % width, y: Math.floor(i / width), value: Array.from(buffer.subarray(4 * i, 4 * i + 4), String) });
    }
    report[name] = entry;
  }
  return report;
}

/**
 * Screen-space differences of an xyz buffer at pixel i, as the fragment shader's dFdx/dFdy
 * would give them (window x right, window y UP: the row above minus this one), from the
 * neighbour on whichever side is covered. Null where neither neighbour is.
 */
export function screenDerivatives({ width, height }, buffer, mask, i) {
  const x = i % width,
    y = Math.floor(i / width);
  const diff = (j, k) => [0, 1, 2].map((c) => buffer[4 * j + c] - buffer[4 * k + c]);
  const dx = x + 1 < width && mask[i + 1] ? diff(i + 1, i) : x > 0 && mask[i - 1] ? diff(i, i - 1) : null;
  // Rows run top to bottom here, window y bottom to top: "up" is the previous row.
  const dy = y > 0 && mask[i - width] ? diff(i - width, i) : y + 1 < height && mask[i + width] ? diff(i, i + width) : null;
  return dx && dy ? { dx, dy } : null;
}
