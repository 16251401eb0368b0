// Texture coordinates for a mesh that has none: a spherical projection with the convention of
// three's SphereGeometry, so a lesson's texture lands on any OBJ as it does on three's sphere.
// The loader calls it on the triangle soup, before welding, where the seam and the poles can
// still be fixed triangle by triangle.

import { BufferAttribute } from 'three';

// Within this distance of the projection axis (relative to the radius) a
// vertex is a pole: its longitude is meaningless.
const POLE = 1e-6;

/**
 * Writes 'uv' by spherical projection around the bounding-sphere centre, with
 * the convention of three's SphereGeometry (r187:
 * x = -cos(2 pi u) sin(theta), y = cos(theta), z = sin(2 pi u) sin(theta),
 * uv = (u, 1 - theta / pi)), so a texture lands on any mesh as on three's
 * sphere: u = atan2(z, -x) / 2 pi in [0, 1), v = latitude in [0, 1].
 *
 * On a non-indexed geometry (triangle soup) two fixes are made per triangle:
 * a triangle crossing the seam gets u + 1 on its corners below 0.5 (u up to
 * about 1 + its angular width; otherwise it would interpolate backwards
 * across the whole texture — use RepeatWrapping or fract(u) in GLSL), and a
 * pole corner takes the mean u of the other corners, as SphereGeometry does.
 * On an indexed geometry neither fix is possible without splitting vertices.
 *
 * @param {BufferGeometry} geometry
 * @returns {BufferGeometry} the same geometry
 */
export function sphericalUVs(geometry) {
  const position = geometry.attributes.position;
  geometry.computeBoundingSphere();
  const { center, radius } = geometry.boundingSphere;
  const uv = new Float32Array(2 * position.count);
  const pole = new Uint8Array(position.count);

  for (let i = 0; i < position.count; i++) {
    const x = position.getX(i) - center.x,
      y = position.getY(i) - center.y,
      z = position.getZ(i) - center.z;
    const length = Math.hypot(x, y, z);
    pole[i] = Math.hypot(x, z) <= POLE * radius ? 1 : 0;
    let u = pole[i] ? 0.5 : Math.atan2(z, -x) / (2 * Math.PI);
    if (u < 0) u += 1;
    uv[2 * i] = u;
    uv[2 * i + 1] = length > 0 ? 1 - Math.acos(Math.min(1, Math.max(-1, y / length))) / Math.PI : 0.5;
  }

  if (geometry.index === null) {
    for (let i = 0; i + 2 < position.count; i += 3) {
      const sides = [i, i + 1, i + 2].filter((k) => !pole[k]);
      const us = sides.map((k) => uv[2 * k]);
      if (Math.max(...us) - Math.min(...us) > 0.5) {
        for (const k of sides) if (uv[2 * k] < 0.5) uv[2 * k] += 1;
      }

      const mean = sides.length ? sides.reduce((sum, k) => sum + uv[2 * k], 0) / sides.length : 0.5;
      for (let k = i; k < i + 3; k++) if (pole[k]) uv[2 * k] = mean;
    }
  }

  geometry.setAttribute('uv', new BufferAttribute(uv, 2));
  return geometry;
}
