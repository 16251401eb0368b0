// OBJ text -> one indexed, unit-sized THREE.BufferGeometry with position,
// normal and uv (and optionally tangent/bitangent), ready for student shaders.
//
// Pipeline, and why in this order:
// 1. checkObj: OBJLoader accepts broken files silently.
// 2. OBJLoader.parse -> one Mesh per o/g block, each a triangle soup (three
//    corners per triangle, nothing shared). Merge them with mergeGeometries.
// 3. fitToUnitSphere BEFORE welding: mergeVertices' tolerance is absolute, so
//    a model measured in kilometres or microns must be brought to unit size
//    first or it would be welded into a few points (or not at all).
// 4. sphericalUVs on the soup, where a triangle crossing the u = 0/1 seam can
//    still get its own copy of the seam vertex.
// 5. Smooth normals, then mergeVertices. mergeVertices hashes ALL attributes
//    (BufferGeometryUtils.js, r187), so vertices that share a position but
//    differ in uv or normal (UV seams, cube edges) stay separate.

import { BufferAttribute, BufferGeometry } from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { mergeGeometries, mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import { checkObj } from './obj-check.js';
import { computeTangentFrames } from './tangents.js';
import { sphericalUVs } from './spherical-uvs.js';

// Weld tolerance after fitting to radius 1: 1e-5 of the model's size.
// Duplicated OBJ corners are bit-identical, so this only decides how close
// two DIFFERENT file vertices must be to be treated as one.
const WELD_TOLERANCE = 1e-5;

/**
 * Parses OBJ text into a single indexed geometry centred at the origin with
 * bounding-sphere radius 1.
 *
 * @param {string} text - contents of an .obj file
 * @param {{tangents?: boolean}} [options] - tangents: also add 'tangent' and
 *   'bitangent' (vec3) from computeTangentFrames
 * @returns {{geometry: BufferGeometry, info: {vertices: number, triangles: number,
 *   generatedNormals: boolean, generatedUVs: boolean, scale: number,
 *   center: import('three').Vector3}}} `center` (file units) was moved to the
 *   origin, then the mesh was scaled by `scale`: file = p / scale + center.
 */
export function meshFromObj(text, { tangents = false } = {}) {
  const counts = checkObj(text);
  const group = new OBJLoader().parse(withoutLinesAndPoints(text));

  const parts = [];
  group.traverse((object) => {
    if (!object.isMesh) return;
    const part = new BufferGeometry();
    // OBJLoader always writes 'normal' (flat face normals where the file
    // has no vn), 'uv' only if some face has vt (with (0,0) fillers for
    // faces that have none) and 'color' if any v line has colours (and
    // then misaligned when only some do). Keep only what is trustworthy.
    for (const name of ['position', 'normal', 'uv']) {
      const attribute = object.geometry.getAttribute(name);
      if (attribute && (name !== 'uv' || counts.hasUVs)) part.setAttribute(name, attribute);
    }

    parts.push(part);
  });

  // (mergeGeometries logs and returns null when attributes differ)
  const soup = parts.length > 1 ? mergeGeometries(parts, false) : parts[0];
  if (!soup || soup.attributes.position.count === 0) {
    throw new Error('mesh: OBJLoader produced no triangles from this file — check its f lines');
  }

  const { center, scale } = fitToUnitSphere(soup);
  if (!counts.hasUVs) sphericalUVs(soup);
  setUnitNormals(soup, counts.hasNormals);

  const geometry = mergeVertices(soup, WELD_TOLERANCE);
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
  if (tangents) computeTangentFrames(geometry);

  return {
    geometry,
    info: {
      vertices: geometry.attributes.position.count,
      triangles: geometry.index.count / 3,
      generatedNormals: !counts.hasNormals,
      generatedUVs: !counts.hasUVs,
      scale,
      center,
    },
  };
}

/**
 * Moves the bounding-sphere centre (three's: the bounding-box centre) to the
 * origin and scales uniformly to radius 1, in the position data itself.
 * Directions (normals, tangents) are unchanged by this transform.
 *
 * @param {BufferGeometry} geometry
 * @returns {{center: import('three').Vector3, scale: number}} what was applied
 */
export function fitToUnitSphere(geometry) {
  geometry.computeBoundingSphere();
  const { center, radius } = geometry.boundingSphere;
  if (!(radius > 0) || !Number.isFinite(radius)) {
    throw new Error(`mesh: cannot scale to view, the bounding sphere has radius ${radius} — all vertices are at one point or not numbers`);
  }

  const before = center.clone();
  const scale = 1 / radius;
  // Already fitted (to float32 precision): leave the data bit-identical.
  if (before.length() <= 1e-7 && Math.abs(radius - 1) <= 1e-7) return { center: before, scale: 1 };

  const position = geometry.attributes.position;
  for (let i = 0; i < position.count; i++) {
    position.setXYZ(i, (position.getX(i) - before.x) * scale, (position.getY(i) - before.y) * scale, (position.getZ(i) - before.z) * scale);
  }

  position.needsUpdate = true;
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
  return { center: before, scale };
}

// Makes 'normal' unit length. Without file normals: smooth normals from
// computeVertexNormals on a copy welded by POSITION ONLY, so shading stays
// smooth across UV seams (welding with the uv would split the sum there).
// A zero result (zero-area or cancelling triangles) falls back to the
// triangle's flat normal from OBJLoader, then to the outward direction, +y.
function setUnitNormals(soup, fromFile) {
  const { position, normal: flat } = soup.attributes;
  const normals = new Float32Array(3 * position.count);
  let smooth = null;
  if (!fromFile) {
    smooth = mergeVertices(new BufferGeometry().setAttribute('position', position), WELD_TOLERANCE);
    smooth.computeVertexNormals();
  }

  for (let i = 0; i < position.count; i++) {
    // mergeVertices keeps corner order: welded corner i is soup vertex i.
    const candidates = [[flat, i], [position, i], [null]];
    if (smooth) candidates.unshift([smooth.attributes.normal, smooth.index.getX(i)]);
    for (const [attribute, v] of candidates) {
      const n = attribute ? [attribute.getX(v), attribute.getY(v), attribute.getZ(v)] : [0, 1, 0];
      const length = Math.hypot(...n);
      if (length > 1e-12 && Number.isFinite(length)) {
        normals.set(
          n.map((x) => x / length),
          3 * i,
        );
        break;
      }
    }
  }

  soup.setAttribute('normal', new BufferAttribute(normals, 3));
}

// OBJLoader turns a whole o/g block into LineSegments or Points as soon as
// it contains one `l` or `p` statement, dropping that block's faces from
// the mesh. Shader lab only draws surfaces, so remove those statements
// (after joining backslash continuations, as OBJLoader does).
function withoutLinesAndPoints(text) {
  return text.replace(/\\\r?\n/g, '').replace(/^[ \t]*[lp](?=[ \t]|\r?$).*$/gm, '');
}
