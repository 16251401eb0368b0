// Unit tests for checkObj and meshFromObj. Run: node --test tests/unit/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { BufferAttribute, BufferGeometry, SphereGeometry, TorusGeometry } from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { checkObj } from '../../js/obj-check.js';
import { fitToUnitSphere, meshFromObj } from '../../js/mesh.js';
import { sphericalUVs } from '../../js/spherical-uvs.js';
import { largeObj } from '../../research/bench/obj-check.js';
import { BARE_CUBE, FACETED_CUBE, QUAD_BARE, QUAD_SHARED, dataMeshes, geometryToObj } from '../fixtures/obj-fixtures.js';

const sphere = new SphereGeometry(1, 16, 8);
const SPHERE_FULL = geometryToObj(sphere);
const SPHERE_BARE = geometryToObj(sphere, { uv: false, normal: false });
const SPHERE_UV_ONLY = geometryToObj(sphere, { normal: false });

const vec = (attribute, i) => [attribute.getX(i), attribute.getY(i), attribute.getZ(i)];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const length = (a) => Math.hypot(...a);

// ----------------------------------------------------------------checkObj

test('checkObj counts elements of valid files', () => {
  const cases = [
    {
      name: 'faceted cube',
      text: FACETED_CUBE,
      want: { vertices: 8, texcoords: 4, normals: 6, faces: 6, triangles: 12, hasUVs: true, hasNormals: true },
    },
    {
      name: 'bare quad',
      text: QUAD_BARE,
      want: { vertices: 4, texcoords: 0, normals: 0, faces: 2, triangles: 2, hasUVs: false, hasNormals: false },
    },
    {
      name: 'negative indices, v//vn, CRLF',
      text: 'v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nvn 0 0 1\r\nf -3//-1 -2//-1 -1//-1\r\n',
      want: { vertices: 3, texcoords: 0, normals: 1, faces: 1, triangles: 1, hasUVs: false, hasNormals: true },
    },
    {
      name: 'faces with and without vt',
      text: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1 2 3\n',
      want: { vertices: 3, texcoords: 1, normals: 0, faces: 2, triangles: 2, hasUVs: false, hasNormals: false },
    },
    {
      name: 'line continuation, comments, w and colours',
      text: '# c\nv 0 0 0 1\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\no thing\nf 1 2 \\\n 3\n',
      want: { vertices: 3, texcoords: 0, normals: 0, faces: 1, triangles: 1, hasUVs: false, hasNormals: false },
    },
    {
      name: 'statements OBJLoader ignores',
      text: 'mtllib a.mtl\nvp 0.5\nconstructor 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\ns off\nusemtl m\nf 1 2 3\n',
      want: { vertices: 3, texcoords: 0, normals: 0, faces: 1, triangles: 1, hasUVs: false, hasNormals: false },
    },
    {
      name: 'pentagon',
      text: 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0 0\nf 1 2 3 4 5\n',
      want: { vertices: 5, texcoords: 0, normals: 0, faces: 1, triangles: 3, hasUVs: false, hasNormals: false },
    },
  ];
  for (const { name, text, want } of cases) assert.deepEqual(checkObj(text), want, name);
});

test('checkObj rejects broken files with exact messages', () => {
  const tri = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
  const cases = [
    [tri + 'f 1 2 4', 'OBJ: line 4: face refers to vertex 4 of 3'],
    [tri + 'f 1 2 0', 'OBJ: line 4: face refers to vertex 0 of 3 (OBJ indices start at 1)'],
    [tri + 'f -1 -2 -4', 'OBJ: line 4: face refers to vertex -4 of 3'],
    // forward reference: OBJLoader resolves indices against vertices read so far
    ['v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0', 'OBJ: line 3: face refers to vertex 3 of 2'],
    [tri + 'vt 0 0\nf 1/1 2/1 3/2', 'OBJ: line 5: face refers to texture coordinate 2 of 1'],
    [tri + 'vn 0 0 1\nf 1//1 2//1 3//9', 'OBJ: line 5: face refers to normal 9 of 1'],
    [tri + 'f 1/1 2/1 3/1', 'OBJ: line 4: face refers to texture coordinate 1 of 0'],
    [tri + 'f 1 2', 'OBJ: line 4: face has 2 vertices, needs at least 3'],
    [
      tri + 'vt 0 0\nf 1/1 2 3/1',
      'OBJ: line 5: face mixes corner forms ("1/1" and "2"); every corner needs the same v, v/vt, v//vn or v/vt/vn form',
    ],
    [tri + 'f 1 2 x', 'OBJ: line 4: face corner "x" is not of the form v, v/vt, v//vn or v/vt/vn (whole numbers)'],
    [tri + 'f 1 2 3.5', 'OBJ: line 4: face corner "3.5" is not of the form v, v/vt, v//vn or v/vt/vn (whole numbers)'],
    [tri + 'f 1/1/1/1 2 3', 'OBJ: line 4: face corner "1/1/1/1" is not of the form v, v/vt, v//vn or v/vt/vn (whole numbers)'],
    ['v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3', 'OBJ: line 2: v needs 3 numbers (x y z), got "v 1 abc 0"'],
    ['v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3', 'OBJ: line 2: v needs 3 numbers (x y z), got "v 1 0"'],
    ['v 0 0 0\nv 1 0 nan\nf 1 2 3', 'OBJ: line 2: v needs 3 numbers (x y z), got "v 1 0 nan"'],
    ['v 0 0 0\nv 1 0 1.5abc\nf 1 2 3', 'OBJ: line 2: v needs 3 numbers (x y z), got "v 1 0 1.5abc"'],
    [tri + 'vt 0.5\nf 1/1 2/1 3/1', 'OBJ: line 4: vt needs 2 numbers (u v), got "vt 0.5"'],
    [tri + 'vn 0 0 z\nf 1//1 2//1 3//1', 'OBJ: line 4: vn needs 3 numbers (x y z), got "vn 0 0 z"'],
    [tri + 'fo 1 2 3', 'OBJ: line 4: unknown statement "fo" (did you mean "f"?)'],
    [tri, 'OBJ: no faces found — is this an OBJ file?'],
    ['', 'OBJ: no faces found — is this an OBJ file?'],
    ['<!DOCTYPE html>\n<html></html>', 'OBJ: no faces found — is this an OBJ file?'],
    // the line number is that of the statement's first physical line
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n2 7', 'OBJ: line 4: face refers to vertex 7 of 3'],
    ['v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 \\\r\n2 7\r\n', 'OBJ: line 4: face refers to vertex 7 of 3'],
  ];
  for (const [text, message] of cases) assert.throws(() => checkObj(text), { message }, JSON.stringify(text));
  assert.throws(() => checkObj(undefined), { message: "OBJ: expected the file's text as a string, got undefined" });
});

test('checkObj reads a large file (200k faces, relative indices) whole and counts it as OBJLoader does', () => {
  // What it costs beside OBJLoader.parse is a row of npm run bench ("OBJ check"), not a test.
  const text = largeObj();
  assert.deepEqual(checkObj(text), {
    vertices: 100000,
    texcoords: 0,
    normals: 0,
    faces: 200000,
    triangles: 200000,
    hasUVs: false,
    hasNormals: false,
  });
  const position = new OBJLoader().parse(text).children[0].geometry.getAttribute('position');
  assert.equal(position.count, 3 * 200000);
});

// ----------------------------------------------------------meshFromObj

test('meshFromObj welds to an indexed geometry without fusing seams', () => {
  const cases = [
    { name: 'faceted cube keeps 6 faces x 4 corners', text: FACETED_CUBE, vertices: 24, triangles: 12 },
    { name: 'shared quad with vt/vn', text: QUAD_SHARED, vertices: 4, triangles: 2 },
    { name: 'bare shared quad', text: QUAD_BARE, vertices: 4, triangles: 2 },
    // three's sphere duplicates the u=0/u=1 column and every pole vertex
    // (different UVs): all 17 x 7 ring vertices and the 16 + 16 pole
    // vertices that triangles use must survive (each pole row has a 17th
    // vertex no triangle refers to; OBJLoader only emits used corners).
    { name: 'three sphere with vt/vn', text: SPHERE_FULL, vertices: 17 * 7 + 16 + 16, triangles: 16 * 8 * 2 - 32 },
    // generated UVs: 16 x 7 ring positions, + 7 second copies on the seam,
    // + 16 copies of each pole (one per fan triangle, u = its mean).
    { name: 'three sphere, positions only', text: SPHERE_BARE, vertices: 16 * 7 + 7 + 32, triangles: 16 * 8 * 2 - 32 },
  ];
  for (const { name, text, vertices, triangles } of cases) {
    const { geometry, info } = meshFromObj(text);
    assert.ok(geometry.index, `${name}: indexed`);
    assert.equal(geometry.attributes.position.count, vertices, name);
    assert.equal(info.vertices, vertices, name);
    assert.equal(info.triangles, triangles, name);
    assert.deepEqual(Object.keys(geometry.attributes).sort(), ['normal', 'position', 'uv'], name);
    for (let k = 0; k < geometry.index.count; k++) assert.ok(geometry.index.getX(k) < vertices);
  }
});

test('meshFromObj merges every o/g block into one geometry', () => {
  const text = 'o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng b\nusemtl red\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\nf 4 6 5\n';
  const { geometry, info } = meshFromObj(text);
  assert.equal(info.triangles, 3);
  assert.equal(geometry.groups.length, 0);
});

test('meshFromObj generates UVs / normals for the whole mesh when some corners lack them', () => {
  // block a has vt and vn, block b has neither: OBJLoader gives b no 'uv' at
  // all, so a naive merge fails, and a's half-set UVs would be meaningless.
  const text =
    'o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n' + 'o b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n';
  const { geometry, info } = meshFromObj(text);
  assert.equal(info.generatedUVs, true);
  assert.equal(info.generatedNormals, true);
  assert.equal(info.triangles, 2);
  assert.ok(geometry.attributes.uv.array.every(Number.isFinite));
  // and within one block: the (0,0) fillers OBJLoader writes are not used
  const one = meshFromObj('v 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0.5 0.5\nf 1/1 2/1 3/1\nf 1 3 2\n');
  assert.equal(one.info.generatedUVs, true);
  const uv = one.geometry.attributes.uv;
  assert.ok([...Array(uv.count).keys()].some((i) => uv.getX(i) !== 0.5 || uv.getY(i) !== 0.5));
});

test('meshFromObj keeps faces of a block that also has l / p statements', () => {
  const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\np 3\n';
  // The surprise this guards against: OBJLoader alone turns the block into lines.
  const raw = new OBJLoader().parse(text);
  assert.equal(raw.children.filter((o) => o.isMesh).length, 0);
  assert.equal(meshFromObj(text).info.triangles, 1);
});

test('meshFromObj uses file normals and UVs when every corner has them', () => {
  const { geometry, info } = meshFromObj(SPHERE_FULL);
  assert.equal(info.generatedNormals, false);
  assert.equal(info.generatedUVs, false);
  // faces are kept in file order, so corner k here is corner k of three's sphere
  for (let k = 0; k < sphere.index.count; k++) {
    const mine = geometry.index.getX(k),
      theirs = sphere.index.getX(k);
    assert.ok(Math.abs(geometry.attributes.uv.getX(mine) - sphere.attributes.uv.getX(theirs)) < 1e-7);
    assert.ok(Math.abs(geometry.attributes.uv.getY(mine) - sphere.attributes.uv.getY(theirs)) < 1e-7);
    assert.ok(dot(vec(geometry.attributes.normal, mine), vec(sphere.attributes.normal, theirs)) > 1 - 1e-6);
  }

  // non-unit file normals are normalised
  const scaled = meshFromObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 5\nf 1//1 2//1 3//1\n').geometry;
  assert.deepEqual(vec(scaled.attributes.normal, 0), [0, 0, 1]);
});

test('missing normals: smooth, unit length, outward on closed convex meshes', () => {
  for (const [name, text] of [
    ['sphere', SPHERE_BARE],
    ['sphere with vt', SPHERE_UV_ONLY],
    ['cube', BARE_CUBE],
  ]) {
    const { geometry, info } = meshFromObj(text);
    assert.equal(info.generatedNormals, true, name);
    const { position, normal } = geometry.attributes;
    for (let i = 0; i < position.count; i++) {
      const n = vec(normal, i),
        p = vec(position, i);
      assert.ok(Math.abs(length(n) - 1) < 1e-6, `${name}: unit normal at ${i}`);
      assert.ok(dot(n, p) > 0, `${name}: outward normal at ${i}`);
      if (name.startsWith('sphere')) assert.ok(dot(n, p) / length(p) > 0.98, `${name}: radial normal at ${i}`);
      // smooth: a cube corner leans towards all three faces (not exactly
      // the diagonal: computeVertexNormals weights by triangle area, and a
      // corner touches one or two triangles per face)
      if (name === 'cube')
        assert.ok(
          n.every((c) => Math.abs(c) > 0.3),
          `${name}: smooth at ${i}: ${n}`,
        );
    }

    // smooth across UV seams: vertices split only by uv share one normal
    for (let i = 0; i < position.count; i++)
      for (let j = i + 1; j < position.count; j++) {
        const p = vec(position, i),
          q = vec(position, j);
        if (length([p[0] - q[0], p[1] - q[1], p[2] - q[2]]) < 1e-6) {
          assert.ok(dot(vec(normal, i), vec(normal, j)) > 1 - 1e-6, `${name}: seam normals ${i}/${j}`);
        }
      }
  }
});

test("missing UVs: spherical projection lands like three's SphereGeometry", () => {
  const { geometry, info } = meshFromObj(SPHERE_BARE);
  assert.equal(info.generatedUVs, true);
  for (let k = 0; k < sphere.index.count; k++) {
    const mine = geometry.index.getX(k),
      theirs = sphere.index.getX(k);
    for (const c of ['getX', 'getY']) {
      const d = geometry.attributes.uv[c](mine) - sphere.attributes.uv[c](theirs);
      assert.ok(Math.abs(d) < 1e-6, `corner ${k} ${c}: ${d}`);
    }
  }
});

test('sphericalUVs: known directions, seam and pole handling', () => {
  // indexed: one value per vertex, seam cannot be split
  const points = [
    [-1, 0, 0, 0, 0.5],
    [0, 0, 1, 0.25, 0.5],
    [1, 0, 0, 0.5, 0.5],
    [0, 0, -1, 0.75, 0.5],
    [0, 1, 0, 0.5, 1],
    [0, -1, 0, 0.5, 0],
    [-1, 1, 0, 0, 0.75],
  ];
  const g = new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(points.flatMap((p) => p.slice(0, 3))), 3));
  g.setIndex([0, 1, 2]);
  sphericalUVs(g);
  points.forEach(([, , , u, v], i) => {
    assert.ok(Math.abs(g.attributes.uv.getX(i) - u) < 1e-6, `u of point ${i}`);
    assert.ok(Math.abs(g.attributes.uv.getY(i) - v) < 1e-6, `v of point ${i}`);
  });

  // soup: a triangle across the seam (u 0.99 / 0.01) gets u + 1 on one side,
  // a pole corner gets the mean u of the others.
  const a = 2 * Math.PI * 0.99,
    b = 2 * Math.PI * 0.01;
  const soup = new BufferGeometry().setAttribute(
    'position',
    new BufferAttribute(
      new Float32Array([
        -Math.cos(a),
        0,
        Math.sin(a),
        -Math.cos(b),
        0,
        Math.sin(b),
        0,
        1,
        0,
        -Math.cos(a),
        0,
        Math.sin(a),
        -Math.cos(b),
        0,
        Math.sin(b),
        0,
        -1,
        0,
        1,
        0,
        0,
        0,
        0,
        1,
        0,
        0,
        -1, // makes the bounding box symmetric about 0
      ]),
      3,
    ),
  );
  sphericalUVs(soup);
  const us = [0, 1, 2].map((i) => soup.attributes.uv.getX(i));
  assert.ok(Math.abs(us[0] - 0.99) < 1e-5 && Math.abs(us[1] - 1.01) < 1e-5 && Math.abs(us[2] - 1) < 1e-5, `seam us ${us}`);

  // no triangle of a generated-UV mesh spans more than half the texture
  const torus = meshFromObj(geometryToObj(new TorusGeometry(1, 0.4, 12, 24), { uv: false })).geometry;
  for (let k = 0; k < torus.index.count; k += 3) {
    const u = [0, 1, 2].map((j) => torus.attributes.uv.getX(torus.index.getX(k + j)));
    assert.ok(Math.max(...u) - Math.min(...u) < 0.5, `torus triangle ${k / 3}`);
  }
});

test('fit to view: radius 1, centre 0, shape kept, for tiny, huge and offset inputs', () => {
  const reference = meshFromObj(SPHERE_FULL).geometry;
  // a unit sphere at the origin stays as it is
  for (let k = 0; k < sphere.index.count; k++) {
    const p = vec(reference.attributes.position, reference.index.getX(k)),
      q = vec(sphere.attributes.position, sphere.index.getX(k));
    assert.ok(Math.max(...p.map((x, j) => Math.abs(x - q[j]))) < 1e-6);
  }

  const cases = [
    { scale: 1e-4, offset: [3e-4, -2e-4, 1e-4] },
    { scale: 1e4, offset: [2e4, -1e4, 5e3] },
    { scale: 1, offset: [10, 20, -30] },
    { scale: 2.5, offset: [0, 0, 0] },
  ];
  for (const { scale, offset } of cases) {
    const name = `scale ${scale}, offset ${offset}`;
    const text = geometryToObj(sphere, { transform: (p) => p.map((x, j) => x * scale + offset[j]) });
    const { geometry, info } = meshFromObj(text);
    geometry.computeBoundingSphere();
    assert.ok(Math.abs(geometry.boundingSphere.radius - 1) < 1e-6, `${name}: radius ${geometry.boundingSphere.radius}`);
    assert.ok(geometry.boundingSphere.center.length() < 1e-6, `${name}: centre`);
    // welding happens after fitting, so tiny inputs are not collapsed
    assert.equal(info.vertices, reference.attributes.position.count, `${name}: vertices`);
    // OBJLoader stores float32, so the input itself is only as precise as
    // 2^-24 of its largest coordinate; the fit cannot be better than that.
    const precision = 1e-6 + (2 ** -22 * Math.max(...offset.map(Math.abs))) / scale;
    assert.ok(Math.abs(info.scale * scale - 1) < precision, `${name}: info.scale ${info.scale}`);
    assert.ok(
      info.center.toArray().every((c, j) => Math.abs(c - offset[j]) < 1e-6 * scale + 1e-6 * Math.abs(offset[j])),
      `${name}: info.center`,
    );
    for (let k = 0; k < geometry.index.count; k++) {
      const p = vec(geometry.attributes.position, geometry.index.getX(k)),
        q = vec(reference.attributes.position, reference.index.getX(k));
      assert.ok(Math.max(...p.map((x, j) => Math.abs(x - q[j]))) < 1e-5, `${name}: corner ${k}`);
    }
  }
});

test('fitToUnitSphere works on any geometry and refuses a point', () => {
  const g = new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array([4, 4, 4, 6, 4, 4, 4, 6, 4]), 3));
  const { center, scale } = fitToUnitSphere(g);
  assert.deepEqual(center.toArray(), [5, 5, 4]);
  assert.ok(Math.abs(scale - 1 / Math.SQRT2) < 1e-12);
  assert.ok(Math.abs(g.attributes.position.getX(0) + Math.SQRT1_2) < 1e-6);
  assert.ok(Math.abs(g.boundingSphere.radius - 1) < 1e-6);

  const point = new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array([1, 2, 3, 1, 2, 3, 1, 2, 3]), 3));
  assert.throws(() => fitToUnitSphere(point), {
    message: 'mesh: cannot scale to view, the bounding sphere has radius 0 — all vertices are at one point or not numbers',
  });
  assert.throws(() => meshFromObj('v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n'), /^Error: mesh: cannot scale to view/);
  assert.throws(() => meshFromObj('v 0 0 0\nf 1 2 3\n'), { message: 'OBJ: line 2: face refers to vertex 2 of 1' });
});

// -------------------------------------------------------data/meshes/*.obj

const files = dataMeshes();
test(`real meshes under data/meshes/ (${files.map((f) => f.name).join(', ') || 'none present yet'})`, { skip: files.length === 0 }, () => {
  for (const { name, text } of files) {
    const counts = checkObj(text);
    const { geometry, info } = meshFromObj(text, { tangents: true });
    assert.equal(info.triangles, counts.triangles, `${name}: triangles`);
    assert.ok(info.vertices <= 3 * info.triangles, `${name}: welded`);
    assert.ok(Math.abs(geometry.boundingSphere.radius - 1) < 1e-6, `${name}: radius`);
    assert.ok(geometry.boundingSphere.center.length() < 1e-6, `${name}: centre`);
    for (const attribute of Object.values(geometry.attributes)) assert.ok(attribute.array.every(Number.isFinite), `${name}: finite`);
    for (let i = 0; i < info.vertices; i++)
      assert.ok(Math.abs(length(vec(geometry.attributes.normal, i)) - 1) < 1e-5, `${name}: unit normal ${i}`);
  }
});
