// Tangent-space normal maps in float64 (handout §5, "Notas adicionales"):
// - a texel (r, g, b) in [0, 1] holds a normal as (x, y, z) + 0.5: subtract 0.5 per channel;
// - the maps are in DirectX convention, the green channel (y) points DOWN, so y is negated;
// - bumpiness (uniform value, 2^slider) multiplies x and y before normalising;
// - the result is brought to view space with the matrix whose columns are the view-space
//   tangent T (increasing u), bitangent B and geometric normal N.

import { normalize, combine } from './vec3.js';
import { unorm8 } from './color.js';

/**
 * Bytes [r, g, b] of a unit tangent-space normal n in DirectX convention (y stored negated),
 * rounded to the nearest 8-bit value. The inverse of decodeNormalDirectX at bumpiness 1, up
 * to that rounding, so tests should compute their expectation from the returned bytes.
 */
export function encodeNormalDirectX(n) {
  const [x, y, z] = normalize(n);
  return [x, -y, z].map((c) => Math.min(255, Math.max(0, Math.round(255 * (0.5 + c / 2)))));
}

/**
 * The unit tangent-space normal a lesson shader gets from an 8-bit DirectX texel.
 * @param {number[]} bytes [r, g, b], 0..255
 * @param {number} [bumpiness=1] the uniform's value (2^slider), not the slider value
 */
export function decodeNormalDirectX(bytes, bumpiness = 1) {
  const [x, y, z] = bytes.map((b) => unorm8(b) - 0.5);
  return normalize([x * bumpiness, -y * bumpiness, z]);
}

/**
 * A tangent-space direction in view space: M_t-c n with M_t-c = [T B N] (columns), §5.
 * @param {{T: number[], B: number[], N: number[]}} frame view-space tangent frame
 */
export function tangentToView({ T, B, N }, nTangent) {
  return normalize(combine([normalize(T), normalize(B), normalize(N)], nTangent));
}
