// The handout's lighting model in float64 (handout §3):
//
//   I = sum over lights of (1/r^2) (c_diff + c_spec (n.h)^m) I_light (n.l)
//
// n, l, h unit; n.l and n.h clamped at 0 ("no pueden ser negativos"); c_spec = 1 per channel;
// several lights add up; everything in view space, so v runs from the point to the camera at
// the origin. The roughness uniform holds 1/m (§3, footnote 3), and the page shows
// to_sRGB(exposure * I) (§2: exposure slider, 2^value).

import { sub, add, scale, mul, dot, normalize, length } from './vec3.js';

/**
 * Exposed linear radiance of one surface point: exposure * I, per channel, before to_sRGB.
 *
 * @param {object} args
 * @param {number[]} args.p view-space point on the surface (not the origin)
 * @param {number[]} args.n surface normal in view space (normalised here)
 * @param {number[]} args.cDiff diffuse coefficient, LINEAR rgb (from_sRGB of the texel)
 * @param {{position: number[], color: number[]}[]} args.lights view-space positions, linear colours I_light
 * @param {number} args.roughness the uniform's value, 1/m (not the log2 slider value)
 * @param {number} args.exposure the uniform's value, a multiplier (not the log2 slider value)
 * @param {number[]} [args.cSpec=[1, 1, 1]] specular coefficient (§3 fixes it to 1)
 * @returns {number[]} [r, g, b], linear and unclamped
 */
export function blinnPhong({ p, n, cDiff, lights, roughness, exposure, cSpec = [1, 1, 1] }) {
  const m = 1 / roughness;
  const nUnit = normalize(n);
  const v = normalize(scale(p, -1)); // point -> camera (origin of view space)
  let I = [0, 0, 0];
  for (const light of lights) {
    const toLight = sub(light.position, p);
    const r = length(toLight);
    // A light exactly on the surface has no direction: its term is undefined, take it as 0.
    if (r === 0) continue;
    const l = scale(toLight, 1 / r);
    const nDotL = Math.max(dot(nUnit, l), 0);
    if (nDotL === 0) continue;
    // l = -v would leave h undefined, but then n.l > 0 implies n.v < 0: the point faces away
    // from the camera and is never shaded, so treat the specular lobe as 0 there.
    const halfway = add(l, v);
    const nDotH = length(halfway) > 0 ? Math.max(dot(nUnit, normalize(halfway)), 0) : 0;
    const brdf = add(cDiff, scale(cSpec, nDotH ** m));
    I = add(I, scale(mul(brdf, light.color), nDotL / (r * r)));
  }
  return scale(I, exposure);
}
