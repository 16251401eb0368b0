// Float64 per-pixel reference for one flat convex polygon in view space: for every pixel whose
// surroundings the polygon covers, the exact point its centre ray hits, shaded by a callback.
// Handout §3 and §5 shade per fragment (Phong shading), so on a flat polygon the reference can
// shade the exact hit point instead of interpolating anything.
//
// Only pixels whose (2 margin + 1)^2 neighbourhood lies entirely inside the polygon get a
// value: the page renders with antialias on, and a silhouette pixel's multisampled colour
// mixes the polygon with the background. The polygon's preimage in the image is convex (a
// projective map keeps lines straight), so a block is inside iff its four outer corners are.

import { viewRay } from './camera.js';
import { rayPlane, polygonPlane, insideConvexPolygon } from './intersect.js';

/**
 * @param {object} args
 * @param {{fov: number, aspect?: number}} args.camera the projection (view space is implied)
 * @param {number} args.width image width in pixels
 * @param {number} args.height image height in pixels
 * @param {number[][]} args.corners the polygon's corners in view space, in boundary order
 * @param {(p: number[], x: number, y: number) => number[]} args.shade display rgb in [0, 1] of
 *   the view-space point p seen at pixel (x, y)
 * @param {number} [args.margin=1] pixels of full coverage required around a compared pixel
 * @returns {{values: Float64Array, mask: Uint8Array, count: number}} values on the 0..255 scale
 *   (unrounded), width*height*3; mask 1 where a value was computed
 */
export function renderFlatPolygon({ camera, width, height, corners, shade, margin = 1 }) {
  const plane = polygonPlane(corners);
  // inside[(j) * (width + 1) + i]: whether image point (i, j), a pixel corner, sees the polygon.
  const W = width + 1;
  const inside = new Uint8Array(W * (height + 1));
  for (let j = 0; j <= height; j++) {
    for (let i = 0; i <= width; i++) {
      // Corner (i, j) is the centre of "pixel" (i - 0.5, j - 0.5).
      const hit = rayPlane(viewRay(camera, width, height, i - 0.5, j - 0.5), plane);
      inside[j * W + i] = hit && insideConvexPolygon(hit.point, corners) ? 1 : 0;
    }
  }
  const values = new Float64Array(width * height * 3);
  const mask = new Uint8Array(width * height);
  let count = 0;
  for (let y = margin; y < height - margin; y++) {
    for (let x = margin; x < width - margin; x++) {
      const x0 = x - margin,
        x1 = x + 1 + margin,
        y0 = y - margin,
        y1 = y + 1 + margin;
      if (!(inside[y0 * W + x0] && inside[y0 * W + x1] && inside[y1 * W + x0] && inside[y1 * W + x1])) continue;
      const hit = rayPlane(viewRay(camera, width, height, x, y), plane);
      const rgb = shade(hit.point, x, y);
      for (let c = 0; c < 3; c++) values[3 * (y * width + x) + c] = 255 * rgb[c];
      mask[y * width + x] = 1;
      count++;
    }
  }
  return { values, mask, count };
}
