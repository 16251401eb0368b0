// Per-vertex tangent frames (tangent T, bitangent B, normal N) for normal
// mapping and anisotropic shading in student shaders.
//
// Method: Eric Lengyel, "Computing Tangent Space Basis Vectors for an
// Arbitrary Mesh", Terathon Software 3D Graphics Library, 2001
// (http://www.terathon.com/code/tangent.html). Every triangle gives the
// directions in which the surface moves as u grows (sdir = dP/du) and as v
// grows (tdir = dP/dv); a vertex sums them over its triangles, then
// Gram-Schmidt makes T orthogonal to N and the sign of (N x T) . B records
// whether the UV layout is mirrored. three's BufferGeometry.computeTangents()
// uses the same method but leaves zero tangents where the sums vanish; here
// every vertex gets a valid frame.
//
// Attributes written: 'tangent' and 'bitangent', Float32, itemSize 3. Note
// that three's built-in materials expect a vec4 'tangent' (w = handedness);
// with itemSize 3 WebGL supplies w = 1, so for three's own normal maps the
// handedness lives only in our 'bitangent'.

import { BufferAttribute } from 'three';

// A triangle whose UV determinant is this small relative to its UV extent
// has collinear or coincident UVs and says nothing about tangent direction.
const UV_DEGENERATE = 1e-9;
// Same idea for zero-area triangles: |e1 x e2| relative to |e1| |e2|.
const AREA_DEGENERATE = 1e-9;
// A summed tangent that is this much shorter than the sum of the lengths
// of its parts has cancelled out (e.g. a fan of triangles around a sphere's
// pole whose u directions point all around) or lies along N.
const CANCELLED = 1e-4;

/**
 * Adds 'tangent' and 'bitangent' (vec3, unit, orthogonal to 'normal') to a
 * geometry that has 'position', 'normal' and 'uv'. Works on indexed and
 * non-indexed triangle geometry. Never writes NaN or zero vectors.
 *
 * @param {import('three').BufferGeometry} geometry
 * @returns {import('three').BufferGeometry} the same geometry
 */
export function computeTangentFrames(geometry) {
  const { position, normal, uv } = geometry.attributes;
  if (!position || !normal || !uv) {
    throw new Error('tangents: geometry needs position, normal and uv attributes (load it with meshFromObj from js/mesh.js)');
  }

  const count = position.count;
  const index = geometry.index;
  const corners = index ? index.count : count;
  const cornerVertex = (k) => (index ? index.getX(k) : k);

  const n = unitNormals(normal);
  const tSum = new Float64Array(3 * count);
  const bSum = new Float64Array(3 * count);
  const tLength = new Float64Array(count); // sum of |sdir| over triangles

  for (let k = 0; k + 2 < corners; k += 3) {
    const a = cornerVertex(k),
      b = cornerVertex(k + 1),
      c = cornerVertex(k + 2);
    const frame = triangleDirections(position, uv, a, b, c);
    if (frame === null) continue;

    const sLength = Math.hypot(...frame.s);
    for (const v of [a, b, c]) {
      for (let j = 0; j < 3; j++) {
        tSum[3 * v + j] += frame.s[j];
        bSum[3 * v + j] += frame.t[j];
      }

      tLength[v] += sLength;
    }
  }

  const T = new Float32Array(3 * count);
  const B = new Float32Array(3 * count);
  const sign = new Float32Array(count); // 0 marks "no own tangent yet"

  // Pass 1: vertices whose own triangles give a usable tangent.
  for (let v = 0; v < count; v++) {
    const t = orthogonalize(n, v, [tSum[3 * v], tSum[3 * v + 1], tSum[3 * v + 2]], tLength[v]);
    if (t === null) continue;
    T.set(t, 3 * v);
    sign[v] = handedness(n, v, t, bSum) || 1;
  }

  // Pass 2: a vertex touched only by degenerate triangles (or whose sum
  // cancelled) borrows the average tangent of the vertices it shares a
  // triangle with, so a collapsed UV corner still follows its neighbours.
  const borrowed = new Float64Array(3 * count);
  const borrowedSign = new Float64Array(count);
  const borrowedCount = new Uint32Array(count);
  for (let k = 0; k + 2 < corners; k += 3) {
    const tri = [cornerVertex(k), cornerVertex(k + 1), cornerVertex(k + 2)];
    for (const v of tri) {
      if (sign[v] !== 0) continue;
      for (const w of tri) {
        if (sign[w] === 0) continue;
        for (let j = 0; j < 3; j++) borrowed[3 * v + j] += T[3 * w + j];
        borrowedSign[v] += sign[w];
        borrowedCount[v]++;
      }
    }
  }

  for (let v = 0; v < count; v++) {
    if (sign[v] === 0) {
      const fromNeighbours = [borrowed[3 * v], borrowed[3 * v + 1], borrowed[3 * v + 2]];
      const t = orthogonalize(n, v, fromNeighbours, borrowedCount[v]) ?? axisTangent(n, v);
      T.set(t, 3 * v);
      sign[v] = handedness(n, v, t, bSum) || Math.sign(borrowedSign[v]) || 1;
    }

    // B = w (N x T), as Lengyel rebuilds it in the shader: unit and
    // orthogonal to both by construction, unlike the raw summed bitangent.
    const [x, y, z] = cross(n, v, T[3 * v], T[3 * v + 1], T[3 * v + 2]);
    B[3 * v] = sign[v] * x;
    B[3 * v + 1] = sign[v] * y;
    B[3 * v + 2] = sign[v] * z;
  }

  geometry.setAttribute('tangent', new BufferAttribute(T, 3));
  geometry.setAttribute('bitangent', new BufferAttribute(B, 3));
  return geometry;
}

// Lengyel's per-triangle solve: with edges e1 = P1 - P0, e2 = P2 - P0 and UV
// deltas (s1, t1), (s2, t2):  sdir = (t2 e1 - t1 e2) / det,
// tdir = (s1 e2 - s2 e1) / det,  det = s1 t2 - s2 t1.
// Returns null for degenerate triangles.
function triangleDirections(position, uv, a, b, c) {
  const e1 = [0, 1, 2].map((j) => position.getComponent(b, j) - position.getComponent(a, j));
  const e2 = [0, 1, 2].map((j) => position.getComponent(c, j) - position.getComponent(a, j));
  const s1 = uv.getX(b) - uv.getX(a),
    t1 = uv.getY(b) - uv.getY(a);
  const s2 = uv.getX(c) - uv.getX(a),
    t2 = uv.getY(c) - uv.getY(a);

  const det = s1 * t2 - s2 * t1;
  const uvScale = Math.max(Math.abs(s1), Math.abs(t1), Math.abs(s2), Math.abs(t2));
  if (!(Math.abs(det) > UV_DEGENERATE * uvScale * uvScale)) return null;

  const area = Math.hypot(...cross3(e1, e2));
  if (!(area > AREA_DEGENERATE * Math.hypot(...e1) * Math.hypot(...e2))) return null;

  const r = 1 / det;
  return {
    s: [0, 1, 2].map((j) => (t2 * e1[j] - t1 * e2[j]) * r),
    t: [0, 1, 2].map((j) => (s1 * e2[j] - s2 * e1[j]) * r),
  };
}

// Gram-Schmidt: T = normalize(t - n (n . t)). Null when the result is not a
// trustworthy direction (cancelled sum, t along n, NaN).
function orthogonalize(n, v, t, magnitude) {
  const d = n[3 * v] * t[0] + n[3 * v + 1] * t[1] + n[3 * v + 2] * t[2];
  const p = [0, 1, 2].map((j) => t[j] - n[3 * v + j] * d);
  const length = Math.hypot(...p);
  if (!(length > CANCELLED * magnitude) || !Number.isFinite(length)) return null;
  return p.map((x) => x / length);
}

// Last resort, deterministic: the coordinate axis least aligned with n,
// projected onto the tangent plane (never parallel to n, so never zero).
function axisTangent(n, v) {
  const abs = [0, 1, 2].map((j) => Math.abs(n[3 * v + j]));
  const axis = [0, 0, 0];
  axis[abs.indexOf(Math.min(...abs))] = 1;
  return orthogonalize(n, v, axis, 1);
}

// w = sign((n x t) . b); 0 when b gives no answer.
function handedness(n, v, t, bSum) {
  const [x, y, z] = cross(n, v, t[0], t[1], t[2]);
  const d = x * bSum[3 * v] + y * bSum[3 * v + 1] + z * bSum[3 * v + 2];
  return Number.isFinite(d) ? Math.sign(d) : 0;
}

function cross(n, v, x, y, z) {
  return cross3([n[3 * v], n[3 * v + 1], n[3 * v + 2]], [x, y, z]);
}

function cross3(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

// Normals as unit float64 vectors. A zero or NaN normal cannot anchor a
// frame, so it is replaced by +z: the frame stays finite and orthonormal.
function unitNormals(normal) {
  const n = new Float64Array(3 * normal.count);
  for (let v = 0; v < normal.count; v++) {
    const x = normal.getX(v),
      y = normal.getY(v),
      z = normal.getZ(v);
    const length = Math.hypot(x, y, z);
    if (length > 0 && Number.isFinite(length)) n.set([x / length, y / length, z / length], 3 * v);
    else n[3 * v + 2] = 1;
  }

  return n;
}
