// Colour encoding for the float64 reference: the sRGB transfer functions and 8-bit storage.
//
// Handout §3, "Nota adicional": lesson pages decode the diffuse texture with from_sRGB() and
// encode the result with to_sRGB(); both are the exact piecewise IEC 61966-2-1 curves (not the
// 2.2 power approximation), so the reference uses the same constants. Inputs are clamped to
// [0, 1] first, as the pages' to_sRGB/from_sRGB do: a display cannot show more than full white.

const clamp01 = (x) => Math.min(1, Math.max(0, x));

/** Linear -> sRGB-encoded, one channel (IEC 61966-2-1, clamped to [0, 1]). */
export function srgbEncode(linear) {
  const c = clamp01(linear);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055;
}

/** sRGB-encoded -> linear, one channel (IEC 61966-2-1, clamped to [0, 1]). */
export function srgbDecode(encoded) {
  const c = clamp01(encoded);
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/**
 * A value in [0, 1] as the byte an 8-bit UNORM colour buffer stores: the nearest of k/255
 * (OpenGL ES 3.0 §2.1.6.1 conversion with round-to-nearest, which SwiftShader uses).
 * Out-of-range values clamp, as the framebuffer does.
 */
export function quantize8(x) {
  return Math.round(255 * clamp01(x));
}

/** An 8-bit texel as the shader reads it: k / 255 exactly (UNORM8 -> float). */
export function unorm8(byte) {
  return byte / 255;
}

/** Per-channel helpers for [r, g, b] arrays. */
export const srgbEncode3 = (rgb) => rgb.map(srgbEncode);
export const srgbDecode3 = (rgb) => rgb.map(srgbDecode);
