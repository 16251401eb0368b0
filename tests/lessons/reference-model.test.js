// The float64 reference (research/reference/) checked on its own, against hand-computed values
// and three.js's camera maths, so a lesson test that fails points at the page, not at the model.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { srgbEncode, srgbDecode, quantize8 } from '../../research/reference/color.js';
import { pixelRay, viewRay, projectView, viewMatrixElements, worldToView } from '../../research/reference/camera.js';
import { rayPlane, insideConvexPolygon, orderConvexPolygon } from '../../research/reference/intersect.js';
import { blinnPhong } from '../../research/reference/blinn-phong.js';
import { encodeNormalDirectX, decodeNormalDirectX, tangentToView } from '../../research/reference/normal-map.js';
import { renderFlatPolygon } from '../../research/reference/flat-polygon.js';
import { compareOnMask, erode } from '../../research/reference/image-diff.js';

const near = (a, b, eps = 1e-12) => Math.abs(a - b) <= eps;
const nearAll = (a, b, eps, what) =>
  assert.ok(
    a.every((x, i) => near(x, b[i], eps)),
    `${what}: [${a}] vs [${b}]`,
  );

// IEC 61966-2-1 values: the breakpoints meet, 0.5 linear encodes to 0.7353569830524495, and
// 204/255 (#cc, the no-texture grey of §2) decodes to 0.6038273388553378.
const SRGB = [
  [0, 0],
  [1, 1],
  [0.0031308, 0.0031308 * 12.92],
  [0.5, 0.7353569830524495],
  [0.6038273388553378, 204 / 255],
  [-0.5, 0],
  [2, 1], // clamped, as the pages' to_sRGB
];
for (const [linear, encoded] of SRGB) {
  test(`§3 reference: srgbEncode(${linear}) = ${encoded} (IEC 61966-2-1, clamped)`, () => {
    assert.ok(near(srgbEncode(linear), encoded, 1e-12), `got ${srgbEncode(linear)}`);
    if (linear >= 0 && linear <= 1) assert.ok(near(srgbDecode(encoded), linear, 1e-12), `decode gave ${srgbDecode(encoded)}`);
  });
}

test('§3 reference: srgbDecode inverts srgbEncode across [0, 1]', () => {
  for (let i = 0; i <= 1000; i++) assert.ok(near(srgbDecode(srgbEncode(i / 1000)), i / 1000, 1e-13), `at ${i / 1000}`);
});

const QUANTIZE = [
  [0, 0],
  [1, 255],
  [-1, 0],
  [2, 255],
  [0.2, 51],
  [127.5 / 255, 128],
  [127.49 / 255, 127],
];
for (const [x, byte] of QUANTIZE) {
  test(`§3 reference: quantize8(${x}) = ${byte}`, () => assert.equal(quantize8(x), byte));
}

// Cameras as OrbitControls leaves them (looking at the origin), checked against three itself.
const CAMERAS = [
  [0, 0, 5],
  [0.5, 0.3, 4],
  [-0.8, -0.8, 1.5],
  [3, -2, -4],
];
for (const position of CAMERAS) {
  test(`§3 reference camera at ${position}: view matrix and pixel rays agree with three's PerspectiveCamera`, () => {
    const [width, height] = [640, 480];
    const camera = { position, target: [0, 0, 0], fov: 70, aspect: width / height };
    const three = new THREE.PerspectiveCamera(70, width / height, 0.01, 50);
    three.position.fromArray(position);
    three.lookAt(0, 0, 0);
    three.updateMatrixWorld();
    nearAll(viewMatrixElements(camera), three.matrixWorldInverse.elements, 1e-12, 'view matrix');
    for (const [px, py] of [
      [0, 0],
      [319.5, 239.5],
      [639, 479],
      [100.25, 400.75],
    ]) {
      const ndc = new THREE.Vector3((2 * (px + 0.5)) / width - 1, 1 - (2 * (py + 0.5)) / height, 0.5);
      const expected = ndc.unproject(three).sub(three.position).normalize().toArray();
      nearAll(pixelRay(camera, width, height, px, py).direction, expected, 1e-9, `ray (${px}, ${py})`);
      const back = projectView(camera, width, height, viewRay(camera, width, height, px, py).direction);
      nearAll(back, [px, py], 1e-9, `projectView (${px}, ${py})`);
    }
  });
}

test('§3 reference: rayPlane hits in front, misses behind and parallel; insideConvexPolygon', () => {
  const plane = { point: [0, 0, -5], normal: [0, 0, 1] };
  const hit = rayPlane({ origin: [0, 0, 0], direction: [0, 0, -1] }, plane);
  assert.deepEqual(hit, { t: 5, point: [0, 0, -5] });
  assert.equal(rayPlane({ origin: [0, 0, 0], direction: [0, 0, 1] }, plane), null);
  assert.equal(rayPlane({ origin: [0, 0, 0], direction: [1, 0, 0] }, plane), null);
  const square = orderConvexPolygon(
    [
      [-1, 1, -5],
      [1, -1, -5],
      [1, 1, -5],
      [-1, -1, -5],
    ],
    [0, 0, 1],
  );
  assert.ok(insideConvexPolygon([0.99, -0.99, -5], square));
  assert.ok(insideConvexPolygon([1, 0, -5], square), 'the boundary counts as inside');
  assert.ok(!insideConvexPolygon([1.01, 0, -5], square));
  assert.ok(!insideConvexPolygon([3, 1, -5], square), 'on an edge line but outside the edge');
});

test('§3 reference: blinnPhong of a light straight in front is (c_diff + c_spec) I_light / r^2, times exposure', () => {
  const cDiff = [0.25, 0.5, 0.75];
  const light = { position: [0, 0, 5], color: [1, 0.5, 2] };
  const out = blinnPhong({ p: [0, 0, -5], n: [0, 0, 3], cDiff, lights: [light], roughness: 1 / 64, exposure: 8 });
  nearAll(
    out,
    cDiff.map((c, i) => (8 * (c + 1) * light.color[i]) / 100),
    1e-15,
    'radiance',
  );
  // A light behind the surface adds nothing (n.l clamped at 0); lights add up.
  const behind = { position: [0, 0, -50], color: [1, 1, 1] };
  nearAll(blinnPhong({ p: [0, 0, -5], n: [0, 0, 1], cDiff, lights: [light, behind], roughness: 1 / 64, exposure: 8 }), out, 0, 'behind');
});

test('§3 reference: blinnPhong uses h = normalize(l + v) and m = 1 / roughness', () => {
  // Light along +x at 45 deg: l = (1, 0, 1)/sqrt 2 from p, v = (0, 0, 1), n = (0, 0, 1).
  const p = [0, 0, -1];
  const lights = [{ position: [1, 0, 0], color: [1, 1, 1] }];
  const nDotL = Math.SQRT1_2;
  const nDotH = Math.cos(Math.PI / 8);
  const out = blinnPhong({ p, n: [0, 0, 1], cDiff: [0, 0, 0], lights, roughness: 1 / 10, exposure: 1 });
  assert.ok(near(out[0], (nDotH ** 10 * nDotL) / 2, 1e-15), `got ${out[0]}`);
});

test('§5 reference: DirectX normal texels store -y, decode subtracts 0.5, bumpiness scales x and y', () => {
  assert.deepEqual(encodeNormalDirectX([0, 0, 1]), [128, 128, 255]);
  const up = encodeNormalDirectX([0, 0.6, 0.8]);
  assert.ok(up[1] < 128, `an up-tilted normal (+y) is stored with green < 128, got ${up}`);
  nearAll(decodeNormalDirectX(up), [0, 0.6, 0.8], 0.01, 'round trip');
  const [x, y, z] = [200, 60, 220].map((b) => b / 255 - 0.5);
  const l = Math.hypot(4 * x, 4 * y, z);
  nearAll(decodeNormalDirectX([200, 60, 220], 4), [(4 * x) / l, (-4 * y) / l, z / l], 1e-15, 'bumpiness 4');
  // [T B N] as columns: tangent x goes along T.
  nearAll(tangentToView({ T: [0, 0, -1], B: [0, 1, 0], N: [1, 0, 0] }, [1, 0, 0]), [0, 0, -1], 0, 'T column');
});

test('§3 reference: renderFlatPolygon covers only pixels whose 3x3 block is inside; compareOnMask counts LSB', () => {
  // A square spanning view-space x, y in [-1, 1] at z = -1 with a 90 deg fov fills a 16 x 16
  // image exactly: every pixel is covered, all but the 1-pixel border have a covered block.
  const corners = [
    [-1, -1, -1],
    [1, -1, -1],
    [1, 1, -1],
    [-1, 1, -1],
  ];
  const { mask, count, values } = renderFlatPolygon({ camera: { fov: 90 }, width: 16, height: 16, corners, shade: () => [0.5, 0.5, 0.5] });
  assert.equal(count, 14 * 14);
  assert.deepEqual(erode(new Uint8Array(256).fill(1), 16, 16, 1), mask);
  const data = Buffer.alloc(16 * 16 * 4, 128);
  data[4 * (5 * 16 + 5)] = 130; // one channel 2 LSB off (reference 127.5 rounds to 128)
  const d = compareOnMask({ width: 16, height: 16, data }, values, mask);
  assert.deepEqual([d.count, d.maxLsb, d.overOne, d.worst.x, d.worst.y], [196, 2, 1, 5, 5]);
});

test("§3 reference: worldToView puts the default camera's target at (0, 0, -5)", () => {
  nearAll(worldToView({ position: [0, 0, 5] }, [0, 0, 0]), [0, 0, -5], 0, 'target');
});
