// Pinhole camera model of the pages' viewer (createViewer): a three.js PerspectiveCamera (vertical fov
// in degrees, no zoom or film offset) at `position` looking at `target` with +y up, as
// OrbitControls leaves it. Handout §3 and §4 work in view (camera) space: the camera at the
// origin looking down -z, +x right, +y up. These functions give, per image pixel, the ray the
// rasteriser samples, so a reference renderer can find the exact surface point it shades.
//
// Image convention (PNG snapshots): pixel (px, py) covers [px, px+1] x [py, py+1] with y DOWN,
// and the rasteriser samples its centre (px + 0.5, py + 0.5).

import { sub, dot, cross, normalize, scale, add } from './vec3.js';

const UP = [0, 1, 0];

/**
 * The camera's orthonormal frame in world space, built exactly like three's Matrix4.lookAt
 * (r187), including its nudge when the view direction is parallel to up.
 * @param {{position: number[], target?: number[]}} camera
 * @returns {{position: number[], right: number[], up: number[], back: number[]}} back = +z_view
 */
export function cameraFrame({ position, target = [0, 0, 0] }) {
  let back = sub(position, target);
  if (dot(back, back) === 0) back = [0, 0, 1];
  back = normalize(back);
  let right = cross(UP, back);
  if (dot(right, right) === 0) {
    back = normalize(Math.abs(UP[2]) === 1 ? [back[0] + 1e-4, back[1], back[2]] : [back[0], back[1], back[2] + 1e-4]);
    right = cross(UP, back);
  }
  right = normalize(right);
  return { position, right, up: cross(back, right), back };
}

/** A world-space point in view space (the camera's viewMatrix). */
export function worldToView(camera, p) {
  const f = cameraFrame(camera);
  const d = sub(p, f.position);
  return [dot(d, f.right), dot(d, f.up), dot(d, f.back)];
}

/** A world-space direction (or normal: the view rotation is orthonormal) in view space. */
export function directionToView(camera, d) {
  const f = cameraFrame(camera);
  return [dot(d, f.right), dot(d, f.up), dot(d, f.back)];
}

/** The view matrix as three stores it (column-major 16 numbers), to check a page's camera. */
export function viewMatrixElements(camera) {
  const f = cameraFrame(camera);
  const t = [-dot(f.right, f.position), -dot(f.up, f.position), -dot(f.back, f.position)];
  return [f.right[0], f.up[0], f.back[0], 0, f.right[1], f.up[1], f.back[1], 0, f.right[2], f.up[2], f.back[2], 0, t[0], t[1], t[2], 1];
}

// Half-extents of the image at distance 1 in front of the camera.
function halfExtents({ fov, aspect }) {
  const h = Math.tan((fov * Math.PI) / 360);
  return [h * aspect, h];
}

/**
 * The ray through image point (px + 0.5, py + 0.5), in view space: origin at the camera
 * (0, 0, 0), unit direction. px, py may be fractional (px = -0.5 is the image's left edge).
 * @param {{fov: number, aspect?: number}} camera fov in degrees (vertical); aspect defaults to width / height
 */
export function viewRay(camera, width, height, px, py) {
  const [hx, hy] = halfExtents({ fov: camera.fov, aspect: camera.aspect ?? width / height });
  const ndcX = (2 * (px + 0.5)) / width - 1;
  const ndcY = 1 - (2 * (py + 0.5)) / height; // image y down, view y up
  return { origin: [0, 0, 0], direction: normalize([ndcX * hx, ndcY * hy, -1]) };
}

/**
 * The ray through image point (px + 0.5, py + 0.5), in world space.
 * @param {{position: number[], target?: number[], fov: number, aspect?: number}} camera
 * @returns {{origin: number[], direction: number[]}} direction is unit length
 */
export function pixelRay(camera, width, height, px, py) {
  const f = cameraFrame(camera);
  const [x, y, z] = viewRay(camera, width, height, px, py).direction;
  const direction = add(add(scale(f.right, x), scale(f.up, y)), scale(f.back, z));
  return { origin: [...f.position], direction };
}

/**
 * Where a view-space point lands in the image, in the same units as pixelRay's (px, py): the
 * inverse of viewRay up to the ray parameter. Null for points at or behind the camera plane.
 */
export function projectView(camera, width, height, p) {
  if (!(p[2] < 0)) return null;
  const [hx, hy] = halfExtents({ fov: camera.fov, aspect: camera.aspect ?? width / height });
  const ndcX = p[0] / (-p[2] * hx);
  const ndcY = p[1] / (-p[2] * hy);
  return [((ndcX + 1) * width) / 2 - 0.5, ((1 - ndcY) * height) / 2 - 0.5];
}
