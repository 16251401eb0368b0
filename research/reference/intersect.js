// Ray-surface intersection for the float64 reference: which exact surface point a pixel's ray
// hits. Handout §3 evaluates lighting per fragment at that point (Phong shading), so the
// reference needs the point itself, not an interpolated approximation of it.

import { add, scale, sub, dot, cross } from './vec3.js';

/**
 * Intersects a ray with the infinite plane through `plane.point` with normal `plane.normal`
 * (any length). Both must be in the same space.
 * @param {{origin: number[], direction: number[]}} ray
 * @param {{point: number[], normal: number[]}} plane
 * @returns {{t: number, point: number[]} | null} null if the ray is parallel to the plane or
 *   the plane is behind the origin (t <= 0)
 */
export function rayPlane(ray, plane) {
  const denom = dot(plane.normal, ray.direction);
  if (denom === 0 || !Number.isFinite(denom)) return null;
  const t = dot(plane.normal, sub(plane.point, ray.origin)) / denom;
  if (!(t > 0)) return null;
  return { t, point: add(ray.origin, scale(ray.direction, t)) };
}

/** The plane of a polygon (its first three non-collinear corners, in order). */
export function polygonPlane(corners) {
  const [a, b] = corners;
  for (let i = 2; i < corners.length; i++) {
    const normal = cross(sub(b, a), sub(corners[i], a));
    if (dot(normal, normal) > 0) return { point: a, normal };
  }
  throw new Error('intersect.polygonPlane: the corners are collinear');
}

/**
 * Whether point p, lying in the plane of the convex polygon `corners` (in order, either
 * winding), is inside it or on its boundary.
 */
export function insideConvexPolygon(p, corners) {
  const { normal } = polygonPlane(corners);
  let sign = 0;
  for (let i = 0; i < corners.length; i++) {
    const a = corners[i];
    const b = corners[(i + 1) % corners.length];
    const side = dot(cross(sub(b, a), sub(p, a)), normal);
    if (side === 0) continue;
    if (sign === 0) sign = Math.sign(side);
    else if (Math.sign(side) !== sign) return false;
  }
  return true;
}

/**
 * Coplanar points (e.g. the distinct corners of a flat mesh) in boundary order around their
 * centroid, counter-clockwise seen from the side `normal` points to. Only meaningful for the
 * corners of a convex polygon.
 */
export function orderConvexPolygon(points, normal) {
  const centre = scale(
    points.reduce((s, p) => add(s, p), [0, 0, 0]),
    1 / points.length,
  );
  // Any in-plane axis u and w = normal x u give an angle for each point.
  const u = sub(
    points.find((p) => dot(sub(p, centre), sub(p, centre)) > 0),
    centre,
  );
  const w = cross(normal, u);
  const angle = (p) => Math.atan2(dot(sub(p, centre), w), dot(sub(p, centre), u));
  return [...points].sort((a, b) => angle(a) - angle(b));
}
