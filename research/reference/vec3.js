// Float64 3-vector arithmetic on plain arrays [x, y, z], shared by the reference modules.
// Plain functions instead of three's Vector3: the reference must not share code (or float32
// uniforms) with what it checks, and arrays are easy to build from JSON sent by a page.

/** a + b */
export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
/** a - b */
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
/** s a, for a number s */
export const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
/** Component-wise a b (colours). */
export const mul = (a, b) => [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
/** a . b */
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** a x b (right-handed) */
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** |a| */
export const length = (a) => Math.hypot(a[0], a[1], a[2]);

/**
 * a / |a|. Throws on a zero or non-finite vector: in the reference a direction that cannot be
 * normalised is a bug in the scene description, not something to paper over.
 */
export function normalize(a) {
  const l = length(a);
  if (!(l > 0) || !Number.isFinite(l)) throw new Error(`vec3.normalize: cannot normalise [${a.join(', ')}]`);
  return [a[0] / l, a[1] / l, a[2] / l];
}

/** Columns c0, c1, c2 times v: c0 v0 + c1 v1 + c2 v2 (a basis change, e.g. tangent -> view). */
export const combine = ([c0, c1, c2], v) => [
  c0[0] * v[0] + c1[0] * v[1] + c2[0] * v[2],
  c0[1] * v[0] + c1[1] * v[1] + c2[1] * v[2],
  c0[2] * v[0] + c1[2] * v[1] + c2[2] * v[2],
];
