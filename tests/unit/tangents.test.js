// Unit tests for computeTangentFrames. Run: node --test tests/unit/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { BoxGeometry, BufferAttribute, BufferGeometry, PlaneGeometry, SphereGeometry, TorusGeometry } from 'three';
import { computeTangentFrames } from '../../js/tangents.js';
import { meshFromObj } from '../../js/mesh.js';
import { FACETED_CUBE, dataMeshes, geometryToObj } from '../fixtures/obj-fixtures.js';

const vec = (attribute, i) => [attribute.getX(i), attribute.getY(i), attribute.getZ(i)];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => a.map((x) => x / Math.hypot(...a));

function frame(geometry, i) {
  const { tangent, bitangent, normal } = geometry.attributes;
  return {
    T: vec(tangent, i),
    B: vec(bitangent, i),
    N: unit(vec(normal, i)),
    w: Math.sign(dot(cross(unit(vec(normal, i)), vec(tangent, i)), vec(bitangent, i))),
  };
}

function assertOrthonormal(geometry, name, tolerance = 1e-5) {
  const { tangent, bitangent } = geometry.attributes;
  assert.equal(tangent.itemSize, 3, `${name}: tangent vec3`);
  assert.equal(bitangent.itemSize, 3, `${name}: bitangent vec3`);
  assert.ok(tangent.array instanceof Float32Array && bitangent.array instanceof Float32Array, `${name}: Float32`);
  for (let i = 0; i < tangent.count; i++) {
    const { T, B, N } = frame(geometry, i);
    const where = `${name}: vertex ${i} T=${T} B=${B} N=${N}`;
    assert.ok([...T, ...B].every(Number.isFinite), `${where}: finite`);
    assert.ok(Math.abs(Math.hypot(...T) - 1) < tolerance, `${where}: |T|`);
    assert.ok(Math.abs(Math.hypot(...B) - 1) < tolerance, `${where}: |B|`);
    assert.ok(Math.abs(dot(T, N)) < tolerance, `${where}: T.N`);
    assert.ok(Math.abs(dot(B, N)) < tolerance, `${where}: B.N`);
    assert.ok(Math.abs(dot(T, B)) < tolerance, `${where}: T.B`);
  }
}

// A triangle list with explicit positions / uvs and one shared normal.
function triangles(positions, uvs, normal = [0, 0, 1], index = null) {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(positions.flat()), 3));
  g.setAttribute('uv', new BufferAttribute(new Float32Array(uvs.flat()), 2));
  g.setAttribute('normal', new BufferAttribute(new Float32Array(positions.flatMap(() => normal)), 3));
  if (index) g.setIndex(index);
  return g;
}

// UV sphere whose poles are ONE shared vertex each: the u directions of the
// pole fan point all around and cancel exactly (the classic NaN case).
function poleFanSphere(w = 12, h = 6) {
  const positions = [[0, 1, 0]],
    uvs = [[0.5, 1]],
    index = [];
  for (let iy = 1; iy < h; iy++)
    for (let ix = 0; ix <= w; ix++) {
      const phi = (2 * Math.PI * ix) / w,
        theta = (Math.PI * iy) / h;
      positions.push([-Math.cos(phi) * Math.sin(theta), Math.cos(theta), Math.sin(phi) * Math.sin(theta)]);
      uvs.push([ix / w, 1 - iy / h]);
    }

  positions.push([0, -1, 0]);
  uvs.push([0.5, 0]);
  const ring = (iy, ix) => 1 + (iy - 1) * (w + 1) + ix,
    bottom = positions.length - 1;
  for (let ix = 0; ix < w; ix++) {
    index.push(0, ring(1, ix), ring(1, ix + 1));
    for (let iy = 1; iy < h - 1; iy++)
      index.push(ring(iy, ix), ring(iy + 1, ix), ring(iy + 1, ix + 1), ring(iy, ix), ring(iy + 1, ix + 1), ring(iy, ix + 1));
    index.push(ring(h - 1, ix), bottom, ring(h - 1, ix + 1));
  }

  const g = triangles(positions, uvs, [0, 0, 1], index);
  g.setAttribute('normal', new BufferAttribute(new Float32Array(positions.flat()), 3));
  return g;
}

const sphere = () => new SphereGeometry(1, 32, 16);
const torus = () => new TorusGeometry(1, 0.4, 16, 32);

test('frames are orthonormal on sphere, cube, torus and loaded meshes', () => {
  const cases = [
    ['three sphere', sphere()],
    ['three box', new BoxGeometry(1, 2, 3)],
    ['three torus', torus()],
    ['non-indexed box', new BoxGeometry().toNonIndexed()],
    ['pole-fan sphere', poleFanSphere()],
    ['OBJ faceted cube', meshFromObj(FACETED_CUBE).geometry],
    ['OBJ sphere with generated uv/normals', meshFromObj(geometryToObj(sphere(), { uv: false, normal: false })).geometry],
    ['OBJ torus with generated uvs', meshFromObj(geometryToObj(torus(), { uv: false })).geometry],
    ...dataMeshes().map(({ name, text }) => [`data/meshes/${name}.obj`, meshFromObj(text).geometry]),
  ];
  for (const [name, geometry] of cases) {
    assert.equal(computeTangentFrames(geometry), geometry, `${name}: returns the geometry`);
    assertOrthonormal(geometry, name);
  }
});

test('meshFromObj({ tangents: true }) adds the frames', () => {
  const { geometry } = meshFromObj(FACETED_CUBE, { tangents: true });
  assert.ok(geometry.attributes.tangent && geometry.attributes.bitangent);
  assertOrthonormal(geometry, 'cube');
  assert.equal(meshFromObj(FACETED_CUBE).geometry.attributes.tangent, undefined);
});

test('tangent follows increasing u, bitangent increasing v (analytic surfaces)', () => {
  const cases = [
    // SphereGeometry: P(u, v) with phi = 2 pi u, so dP/du ~ (z, 0, -x); v grows upward.
    {
      name: 'sphere',
      geometry: sphere(),
      dPdu: ([x, , z]) => [z, 0, -x],
      dPdv: () => [0, 1, 0],
      skip: ([x, , z]) => Math.hypot(x, z) < 0.2,
    },
    // TorusGeometry: u runs around the main ring (about z), v around the tube.
    { name: 'torus', geometry: torus(), dPdu: ([x, y]) => [-y, x, 0], dPdv: null, skip: () => false },
  ];
  for (const { name, geometry, dPdu, dPdv, skip } of cases) {
    computeTangentFrames(geometry);
    const reference = geometry.clone();
    // three's own Lengyel port (vec4, w = handedness). It reuses an existing
    // 'tangent' of the right count WITHOUT checking itemSize, so ours must go.
    reference.deleteAttribute('tangent');
    reference.computeTangents();
    for (let i = 0; i < geometry.attributes.position.count; i++) {
      const p = vec(geometry.attributes.position, i);
      if (skip(p)) continue;
      const { T, B, w } = frame(geometry, i);
      assert.ok(dot(T, unit(dPdu(p))) > 0.99, `${name} ${i}: T along dP/du`);
      if (dPdv) assert.ok(dot(B, dPdv(p)) > 0, `${name} ${i}: B along dP/dv`);
      assert.ok(dot(T, vec(reference.attributes.tangent, i)) > 0.999, `${name} ${i}: agrees with three`);
      assert.equal(w, reference.attributes.tangent.getW(i), `${name} ${i}: handedness agrees with three`);
    }
  }

  // cube: every vertex lies on one flat face, so T is that face's dP/du exactly
  const box = new BoxGeometry(2, 2, 2);
  computeTangentFrames(box);
  const { position, uv } = box.attributes;
  for (let k = 0; k < box.index.count; k += 3) {
    const [a, b, c] = [0, 1, 2].map((j) => box.index.getX(k + j));
    const e1 = vec(position, b).map((x, j) => x - vec(position, a)[j]),
      e2 = vec(position, c).map((x, j) => x - vec(position, a)[j]);
    const s1 = uv.getX(b) - uv.getX(a),
      t1 = uv.getY(b) - uv.getY(a),
      s2 = uv.getX(c) - uv.getX(a),
      t2 = uv.getY(c) - uv.getY(a);
    const dPdu = unit(e1.map((x, j) => (t2 * x - t1 * e2[j]) / (s1 * t2 - s2 * t1)));
    for (const v of [a, b, c]) assert.ok(dot(frame(box, v).T, dPdu) > 0.9999, `box triangle ${k / 3} vertex ${v}`);
  }
});

test('handedness: mirrored UVs give w = -1, B still along increasing v', () => {
  const quad = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
  ];
  const cases = [
    {
      name: 'plain',
      uvs: [
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
      ],
      T: [1, 0, 0],
      B: [0, 1, 0],
      w: 1,
    },
    {
      name: 'u mirrored',
      uvs: [
        [1, 0],
        [0, 0],
        [0, 1],
        [1, 1],
      ],
      T: [-1, 0, 0],
      B: [0, 1, 0],
      w: -1,
    },
    {
      name: 'v mirrored',
      uvs: [
        [0, 1],
        [1, 1],
        [1, 0],
        [0, 0],
      ],
      T: [1, 0, 0],
      B: [0, -1, 0],
      w: -1,
    },
    {
      name: 'rotated 180 deg',
      uvs: [
        [1, 1],
        [0, 1],
        [0, 0],
        [1, 0],
      ],
      T: [-1, 0, 0],
      B: [0, -1, 0],
      w: 1,
    },
    {
      name: 'rotated 90 deg',
      uvs: [
        [0, 1],
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      T: [0, 1, 0],
      B: [-1, 0, 0],
      w: 1,
    },
  ];
  for (const { name, uvs, T, B, w } of cases) {
    const g = computeTangentFrames(triangles(quad, uvs, [0, 0, 1], [0, 1, 2, 0, 2, 3]));
    for (let i = 0; i < 4; i++) {
      const f = frame(g, i);
      assert.ok(dot(f.T, T) > 0.9999, `${name} ${i}: T=${f.T}`);
      assert.ok(dot(f.B, B) > 0.9999, `${name} ${i}: B=${f.B}`);
      assert.equal(f.w, w, `${name} ${i}: w`);
    }
  }

  // a mirrored half on a real mesh: three's PlaneGeometry with u flipped on x < 0
  const plane = new PlaneGeometry(2, 1, 4, 1).toNonIndexed();
  const { position, uv } = plane.attributes;
  for (let k = 0; k < position.count; k += 3) {
    if (position.getX(k) + position.getX(k + 1) + position.getX(k + 2) < 0) for (let j = k; j < k + 3; j++) uv.setX(j, 1 - uv.getX(j));
  }

  computeTangentFrames(plane);
  for (let i = 0; i < position.count; i += 3) {
    const left = position.getX(i) + position.getX(i + 1) + position.getX(i + 2) < 0;
    assert.equal(frame(plane, i).w, left ? -1 : 1, `plane triangle ${i / 3}`);
  }
});

test('degenerate UVs, zero area, t along n and poles never give NaN or zero vectors', () => {
  const tri = [
    [0, 0, 0],
    [1, 0, 0],
    [0, 1, 0],
  ];
  const cases = [
    {
      name: 'all three UVs equal',
      g: triangles(tri, [
        [0.3, 0.3],
        [0.3, 0.3],
        [0.3, 0.3],
      ]),
    },
    {
      name: 'collinear UVs',
      g: triangles(tri, [
        [0, 0],
        [0.5, 0.5],
        [1, 1],
      ]),
    },
    {
      name: 'all UVs zero, normal along x',
      g: triangles(
        [
          [0, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ],
        [
          [0, 0],
          [0, 0],
          [0, 0],
        ],
        [1, 0, 0],
      ),
    },
    {
      name: 'zero-area triangle',
      g: triangles(
        [
          [1, 1, 1],
          [1, 1, 1],
          [1, 1, 1],
        ],
        [
          [0, 0],
          [1, 0],
          [0, 1],
        ],
      ),
    },
    {
      name: 'normal parallel to dP/du',
      g: triangles(
        tri,
        [
          [0, 0],
          [1, 0],
          [0, 1],
        ],
        [1, 0, 0],
      ),
    },
    {
      name: 'zero normal attribute',
      g: triangles(
        tri,
        [
          [0, 0],
          [1, 0],
          [0, 1],
        ],
        [0, 0, 0],
      ),
    },
    { name: 'pole-fan sphere', g: poleFanSphere() },
    { name: 'three sphere (pole per segment)', g: sphere() },
    { name: 'OBJ sphere, generated UVs', g: meshFromObj(geometryToObj(sphere(), { uv: false })).geometry },
  ];
  for (const { name, g } of cases) {
    computeTangentFrames(g);
    // a zero normal has no frame to be orthogonal to: the code uses +z
    if (name === 'zero normal attribute') g.setAttribute('normal', new BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), 3));
    assertOrthonormal(g, name);
  }

  // the fallback is deterministic: axis least aligned with n, projected
  const flat = computeTangentFrames(
    triangles(tri, [
      [0.3, 0.3],
      [0.3, 0.3],
      [0.3, 0.3],
    ]),
  );
  assert.deepEqual(vec(flat.attributes.tangent, 0), [1, 0, 0]);

  // poles specifically: the pole vertices of the fan sphere
  const fan = computeTangentFrames(poleFanSphere());
  for (const i of [0, fan.attributes.position.count - 1]) {
    const { T, B, N } = frame(fan, i);
    assert.ok(Math.abs(Math.abs(N[1]) - 1) < 1e-6, 'is a pole');
    assert.ok(Math.hypot(...T) > 0.99 && Math.hypot(...B) > 0.99, `pole ${i}`);
  }
});

test("a vertex touched only by a degenerate triangle borrows its neighbours' tangent", () => {
  // quad 0-1-2-3 with UVs turned 90 degrees (T = +y, B = -x), plus a sliver
  // 3-2-4 whose UVs are collinear: vertex 4 has no UV direction of its own,
  // so it follows vertices 2 and 3 (+y), not the axis fallback (+x for +z).
  const positions = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0.5, 2, 0],
  ];
  const uvs = [
    [0, 1],
    [0, 0],
    [1, 0],
    [1, 1],
    [1, 0.5],
  ];
  const index = [0, 1, 2, 0, 2, 3, 3, 2, 4];
  const g = computeTangentFrames(triangles(positions, uvs, [0, 0, 1], index));
  assertOrthonormal(g, 'sliver');
  const { T, B, w } = frame(g, 4);
  assert.ok(dot(T, [0, 1, 0]) > 0.9999, `T=${T}`);
  assert.ok(dot(B, [-1, 0, 0]) > 0.9999, `B=${B}`);
  assert.equal(w, 1);

  // ...with mirrored neighbours it inherits w = -1 too
  const mirrored = computeTangentFrames(
    triangles(
      positions,
      uvs.map(([u, v]) => [1 - u, v]),
      [0, 0, 1],
      index,
    ),
  );
  assert.equal(frame(mirrored, 2).w, -1);
  assert.equal(frame(mirrored, 4).w, -1);
});

test('computeTangentFrames says what is missing', () => {
  const g = new BoxGeometry();
  g.deleteAttribute('uv');
  assert.throws(() => computeTangentFrames(g), {
    message: 'tangents: geometry needs position, normal and uv attributes (load it with meshFromObj from js/mesh.js)',
  });
});
