// The sphere rows' references ("for the sphere-segments rows the geometry
// error against the analytic sphere"), in float64:
// - image: phong.html's default scene (the untextured #cccccc sphere of radius 1 at the origin,
//   the two lights, the default camera) with every pixel's ray hitting the exact unit sphere,
//   shaded by the handout's formula at the exact point with the exact normal;
// - geometry: how far a tessellated sphere's triangles sink inside the unit sphere, in mesh
//   units and as the inward shift of the silhouette in pixels.

import { viewRay, worldToView } from '../reference/camera.js';
import { blinnPhong } from '../reference/blinn-phong.js';
import { srgbDecode, srgbEncode3 } from '../reference/color.js';
import { erode } from '../reference/image-diff.js';
import { dot, sub, scale, add, cross, length } from '../reference/vec3.js';

/**
 * Float64 picture of the unit sphere under the lesson's shading.
 * @param {{width: number, height: number, camera: {position: number[], fov: number}, lights: {position: number[], color: number[]}[],
 *   exposure: number, roughness: number, texel?: number}} scene uniform values (not slider values); texel: the
 *   8-bit grey of the 1x1 diffuse stand-in (204 = #cc)
 * @returns {{values: Float64Array, mask: Uint8Array}} values on the 0..255 scale; mask: pixels whose
 *   3x3 neighbourhood of centre rays all hit the sphere (no silhouette pixel, which MSAA blends)
 */
export function analyticSphere({ width, height, camera, lights, exposure, roughness, texel = 204 }) {
  const cam = { ...camera, aspect: width / height };
  const centre = worldToView(cam, [0, 0, 0]);
  const viewLights = lights.map((l) => ({ position: worldToView(cam, l.position), color: l.color }));
  const cDiff = [0, 1, 2].map(() => srgbDecode(texel / 255));
  const values = new Float64Array(width * height * 3);
  const hits = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const { direction: d } = viewRay(cam, width, height, x, y);
      const b = dot(d, centre);
      const disc = b * b - dot(centre, centre) + 1;
      if (disc < 0) continue;
      const p = scale(d, b - Math.sqrt(disc)); // the nearer intersection: the front of the sphere
      const rgb = srgbEncode3(blinnPhong({ p, n: sub(p, centre), cDiff, lights: viewLights, roughness, exposure }));
      const i = y * width + x;
      hits[i] = 1;
      for (let c = 0; c < 3; c++) values[3 * i + c] = 255 * rgb[c];
    }
  }
  return { values, mask: erode(hits, width, height, 1) };
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, section 5.1.5).
function closestOnTriangle(p, a, b, c) {
  const ab = sub(b, a),
    ac = sub(c, a),
    ap = sub(p, a);
  const d1 = dot(ab, ap),
    d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const bp = sub(p, b),
    d3 = dot(ab, bp),
    d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return add(a, scale(ab, d1 / (d1 - d3)));
  const cp = sub(p, c),
    d5 = dot(ab, cp),
    d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return add(a, scale(ac, d2 / (d2 - d6)));
  const va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return add(b, scale(sub(c, b), (d4 - d3) / (d4 - d3 + (d5 - d6))));
  const denom = 1 / (va + vb + vc);
  return add(a, add(scale(ab, vb * denom), scale(ac, vc * denom)));
}

/**
 * Deepest point of a mesh inside the unit sphere: max over triangles of 1 - |closest point to the
 * centre|, and the silhouette's inward shift in pixels for a camera at `distance` with vertical
 * `fov` (degrees) and an image `height` pixels tall.
 * @param {import('three').BufferGeometry} geometry indexed, centred at the origin
 */
export function sphereDeviation(geometry, { distance = 5, fov = 70, height = 1024 } = {}) {
  const pos = geometry.attributes.position;
  const index = geometry.index.array;
  const at = (k) => [pos.getX(k), pos.getY(k), pos.getZ(k)];
  let worst = 0;
  for (let t = 0; t < index.length; t += 3) {
    const [a, b, c] = [at(index[t]), at(index[t + 1]), at(index[t + 2])];
    if (length(cross(sub(b, a), sub(c, a))) === 0) continue; // degenerate (pole fans)
    worst = Math.max(worst, 1 - length(closestOnTriangle([0, 0, 0], a, b, c)));
  }
  // A sphere of radius r at distance D fills tan(asin(r / D)) of the half-height tan(fov / 2).
  const silhouette = (r) => ((height / 2) * (r / Math.sqrt(distance * distance - r * r))) / Math.tan((fov * Math.PI) / 360);
  return { radial: worst, pixels: silhouette(1) - silhouette(1 - worst) };
}
