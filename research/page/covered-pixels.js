// The geometry quantities of a float pass sent only where the mesh covers the canvas, to move
// less through the driver: a sweep state reads eight RGBA32F targets, and carrying them to Node
// cost most of the state (bench RESULTS, "Float passes"). Lossless by
// construction: a quantity is packed only if every pixel outside the coverage holds the clear
// value (0, 0, 0, 0), so the float64 reference's decodePass rebuilds the very buffer
// the page read; a quantity that does not (or the colour, which covers the whole frame) is
// sent whole.
//
// Coverage: w = 1 in the position target (else the first geometry target), the front faces of
// the mesh (as the geometry pass draws them).

/** Which pixels count: 1 where `source`'s w is 1. */
export function coverageOf(source, pixels) {
  const mask = new Uint8Array(pixels);
  for (let i = 0; i < pixels; i++) mask[i] = source[4 * i + 3] === 1 ? 1 : 0;
  return mask;
}

// On the bits, so that -0 (or a NaN) outside the coverage keeps its quantity whole.
function clearOutside(buffer, mask) {
  const bits = new Uint32Array(buffer.buffer, buffer.byteOffset, buffer.length);
  return mask.every((m, i) => m || (bits[4 * i] | bits[4 * i + 1] | bits[4 * i + 2] | bits[4 * i + 3]) === 0);
}

/**
 * buffers: { quantity: Float32Array RGBA of `pixels` }. Returns { buffers, coverage, packed }:
 * the packed quantities hold the covered pixels' RGBA in pixel order; coverage is null (and
 * nothing packed) when there is no geometry quantity.
 */
export function packCovered(buffers, pixels) {
  const geometry = Object.keys(buffers).filter((q) => q !== 'color');
  if (!geometry.length) return { buffers, coverage: null, packed: [] };
  const coverage = coverageOf(buffers.position ?? buffers[geometry[0]], pixels);
  const count = coverage.reduce((n, m) => n + m, 0);
  const out = { ...buffers };
  const packed = [];
  for (const q of geometry) {
    if (!clearOutside(buffers[q], coverage)) continue;
    const compact = new Float32Array(4 * count);
    for (let i = 0, k = 0; i < pixels; i++) if (coverage[i]) compact.set(buffers[q].subarray(4 * i, 4 * i + 4), 4 * k++);
    out[q] = compact;
    packed.push(q);
  }
  return { buffers: out, coverage, packed };
}
