// The float64 reference renderer's building blocks (research/reference/, research/accuracy/), in Node,
// against hand-computed values: texture and cube-map lookups, mip levels and levels of detail,
// the lessons' equations on single fragments, the float-pass decoding, heatmaps and fixtures.
// So a failing accuracy test points at the page or the GPU, not at the model.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import pngjs from 'pngjs';
import { decodeImage, sampleBilinear, solidImage } from '../../research/reference/texture.js';
import { cubeFace, sampleCube, threeOrientation, FACES } from '../../research/reference/cube-map.js';
import { mipChain, roundHalfEven, piecewiseLog2, lambda2D, lambdaCube, sampleMipmapped } from '../../research/reference/mipmap.js';
import { LESSON_SHADERS, LESSON_LOOKUPS, mappedNormal, mirrorLookup } from '../../research/reference/lesson-shading.js';
import { decodeFloat32, decodePass, coverageMask, nonFinite, screenDerivatives } from '../../research/reference/float-pass.js';
import { renderReference } from '../../research/reference/page-reference.js';
import { blinnPhong } from '../../research/reference/blinn-phong.js';
import { srgbEncode3, srgbDecode3 } from '../../research/reference/color.js';
import { heatmapImage, lsbMap, RAMP } from '../../research/accuracy/heatmap.js';
import { scaleObj, collapseUvs } from '../../research/accuracy/fixtures.js';
import { formatReport } from '../../research/accuracy/report.js';

const near = (a, b, eps, what) =>
  assert.ok(
    a.every((x, i) => Math.abs(x - b[i]) <= eps),
    `${what}: [${a}] vs [${b}]`,
  );
/** An image from rows of [r, g, b] texels, top row first (file order). */
const image = (rows) => ({
  width: rows[0].length,
  height: rows.length,
  data: Uint8Array.from(rows.flat().flatMap((rgb) => [...rgb, 255])),
});
// 2x2: file rows top [A B], bottom [C D].
const [A, B, C, D] = [
  [255, 0, 0],
  [0, 255, 0],
  [0, 0, 255],
  [255, 255, 255],
];
const QUAD = image([
  [A, B],
  [C, D],
]);
const unit = (rgb) => rgb.map((x) => x / 255);

// texture2D at magnification (sampleBilinear): flipY puts uv (0, 0) at the file's bottom-left.
const BILINEAR = [
  { uv: [0.25, 0.25], expect: unit(C), why: 'texel centre, bottom-left of the file (flipY)' },
  { uv: [0.75, 0.75], expect: unit(B), why: 'texel centre, top-right' },
  { uv: [0.5, 0.5], expect: [A, B, C, D].reduce((s, t) => s.map((x, c) => x + t[c] / 4 / 255), [0, 0, 0]), why: 'the four texels equally' },
  { uv: [0, 0.25], expect: unit(C).map((x, c) => (x + D[c] / 255) / 2), why: 'u = 0 repeats: half the last column' },
  { uv: [0.25, 0], expect: unit(C), why: 'v = 0 clamps to the bottom row' },
  { uv: [1.25, 0.25], expect: unit(C), why: 'u = 1.25 repeats to 0.25' },
];
for (const { uv, expect, why } of BILINEAR) {
  test(`texture.js: sampleBilinear at (${uv}) is ${why}`, () => near(sampleBilinear(QUAD, ...uv), expect, 1e-12, 'texel'));
}

test('texture.js: decodeImage reads PNG by signature and names the module when it cannot', () => {
  const png = new pngjs.PNG({ width: 2, height: 2 });
  png.data.set(QUAD.data);
  assert.deepEqual(decodeImage(pngjs.PNG.sync.write(png)), { width: 2, height: 2, data: Uint8Array.from(QUAD.data) });
  assert.throws(() => decodeImage(Buffer.from('GIF89a'), 'x.gif'), /reference\/texture: x.gif is neither PNG nor JPEG/);
  assert.deepEqual(Array.from(solidImage([204, 204, 204]).data), [204, 204, 204, 255]);
});

// OpenGL ES 3.0, table 3.21: major axis -> face, (sc, tc) -> (s, t).
const FACE_TABLE = [
  [[1, 0, 0], 'posx', 0.5, 0.5],
  [[-1, 0, 0], 'negx', 0.5, 0.5],
  [[0, 1, 0], 'posy', 0.5, 0.5],
  [[0, -1, 0], 'negy', 0.5, 0.5],
  [[0, 0, 1], 'posz', 0.5, 0.5],
  [[0, 0, -1], 'negz', 0.5, 0.5],
  [[1, 0.5, 0.25], 'posx', (1 - 0.25) / 2, (1 - 0.5) / 2],
  [[-2, 0.5, 1], 'negx', (1 + 0.5) / 2, (1 - 0.25) / 2],
  [[0.2, 0.8, -0.4], 'posy', (1 + 0.25) / 2, (1 - 0.5) / 2],
  [[0.2, -0.8, -0.4], 'negy', (1 + 0.25) / 2, (1 + 0.5) / 2],
  [[0.4, -0.2, 0.8], 'posz', (1 + 0.5) / 2, (1 + 0.25) / 2],
  [[0.4, -0.2, -0.8], 'negz', (1 - 0.5) / 2, (1 + 0.25) / 2],
];
for (const [d, face, s, t] of FACE_TABLE) {
  test(`cube-map.js: direction (${d}) selects ${face} at (${s}, ${t})`, () => {
    const got = cubeFace(d);
    assert.equal(got.face, face);
    near([got.s, got.t], [s, t], 1e-15, 'face coordinates');
  });
}

// Six 4x4 faces of one colour each: a lookup at an edge is seamless (OpenGL ES 3.0, 3.8.9.1).
const COLOURS = { posx: [255, 0, 0], negx: [0, 255, 0], posy: [0, 0, 255], negy: [255, 255, 0], posz: [0, 255, 255], negz: [255, 0, 255] };
const CUBE = Object.fromEntries(FACES.map((f) => [f, image(Array(4).fill(Array(4).fill(COLOURS[f])))]));
test('cube-map.js: sampleCube is the face colour inside a face and half each across the +x/+z edge', () => {
  near(sampleCube(CUBE, [1, 0.1, -0.2]), unit(COLOURS.posx), 1e-12, 'inside +x');
  // (1, 0, 1): a tie that goes to +x at s = 0, half a texel from the edge: half of it is +z's.
  near(
    sampleCube(CUBE, [1, 0, 1]),
    unit(COLOURS.posx).map((x, c) => (x + COLOURS.posz[c] / 255) / 2),
    1e-12,
    'edge',
  );
  assert.throws(() => cubeFace([0, 0, 0]), /reference\/cube-map/);
});

test('mipmap.js: levels halve to 1x1, each texel the 2x2 mean rounded ties-to-even', () => {
  // 4x2 with means 0.5, 1.5 (ties) and 2.25 in the first channel.
  const img = image([
    [
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
    ],
    [
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
    ],
  ]);
  const levels = mipChain(img);
  assert.deepEqual(
    levels.map((l) => [l.width, l.height]),
    [
      [4, 2],
      [2, 1],
      [1, 1],
    ],
  );
  assert.deepEqual([levels[1].data[0], levels[1].data[4]], [0, 2], 'means 0.5 and 1.5 round to even');
  assert.equal(levels[2].data[0], 1, 'mean of 0 and 2');
  assert.deepEqual([0.5, 1.5, 2.5, 2.25, 2.75, -0.5].map(roundHalfEven), [0, 2, 2, 2, 3, -0]);
});

// SwiftShader: 2D lambda = log2(rho^4) / 4, cube lambda = log2(rho^2) / 2, each log2 piecewise
// linear in the mantissa (e + m - 1): for rho = 3, (6 + 81/64 - 1) / 4 and (3 + 9/8 - 1) / 2.
const LAMBDA = [
  { texels: 1, exact: 0, swift2D: 0, swiftCube: 0 },
  { texels: 2, exact: 1, swift2D: 1, swiftCube: 1 },
  { texels: 3, exact: Math.log2(3), swift2D: (6 + 81 / 64 - 1) / 4, swiftCube: (3 + 9 / 8 - 1) / 2 },
  { texels: 0.5, exact: -1, swift2D: -1, swiftCube: -1 },
];
for (const { texels, exact, swift2D, swiftCube } of LAMBDA) {
  test(`mipmap.js: a footprint of ${texels} texels per pixel has lambda ${exact.toFixed(3)} (SwiftShader's ${swift2D}, cube ${swiftCube})`, () => {
    const size = { width: 256, height: 128 };
    const dx = [texels / 256, 0],
      dy = [0, texels / 256 / 2];
    assert.ok(Math.abs(lambda2D(size, dx, dy, 'spec') - exact) < 1e-12);
    assert.ok(Math.abs(lambda2D(size, dx, dy, 'swiftshader') - swift2D) < 1e-6);
    // A cube face 256 wide, 2 texels per pixel in s (ds = dx / 2 at the face centre).
    const d = (2 * texels) / 256;
    assert.ok(Math.abs(lambdaCube(256, [0, 0, 1], [d, 0, 1], [0, d, 1], 'spec') - exact) < 1e-9);
    assert.ok(Math.abs(lambdaCube(256, [0, 0, 1], [d, 0, 1], [0, d, 1], 'swiftshader') - swiftCube) < 1e-6);
  });
}

test('mipmap.js: the piecewise log2 is exact at powers of two and within 0.0861 between', () => {
  for (let x = 1 / 64; x < 64; x *= 1.01) assert.ok(Math.abs(piecewiseLog2(x) - Math.log2(x)) < 0.0861, `at ${x}`);
  assert.deepEqual([0.25, 1, 8].map(piecewiseLog2), [-2, 0, 3]);
});

test('mipmap.js: lambda 0.5 mixes levels 0 and 1 half and half; below 0 is level 0', () => {
  const img = image([
    [A, B],
    [C, D],
  ]);
  const l0 = sampleBilinear(img, 0.3, 0.6),
    l1 = sampleBilinear(mipChain(img)[1], 0.3, 0.6);
  near(
    sampleMipmapped(img, 0.3, 0.6, 0.5),
    l0.map((x, c) => (x + l1[c]) / 2),
    1e-12,
    'trilinear',
  );
  near(sampleMipmapped(img, 0.3, 0.6, -3), l0, 0, 'magnified');
  near(sampleMipmapped(img, 0.3, 0.6, 9), l1, 0, 'clamped to the last level');
});

// One fragment, view space: the sphere's front point at the default camera.
const FRAG = { p: [0.1, 0.2, -4.2], n: [0.1, 0.2, 0.9], uv: [0.3, 0.6], T: [1, 0, -0.1], B: [0, 1, -0.2] };
const SCENE = {
  lights: [
    { position: [50, 50, 100], color: [0.8, 0.8, 0.8] },
    { position: [-50, -50, -55], color: [0.5, 0.5, 0.6] },
  ],
  exposure: 2 ** 14,
  roughness: 2 ** -8,
  bumpiness: 2,
};
const TEXEL = [0.8, 0.6, 0.4];
const withTexels = (frag, texel = TEXEL) => ({ ...frag, texture2D: () => texel, textureCube: () => texel });

test('lesson-shading.js: phong is to_sRGB of the handout sum with c_diff = from_sRGB(texel)', () => {
  const expect = srgbEncode3(
    blinnPhong({
      p: FRAG.p,
      n: FRAG.n,
      cDiff: srgbDecode3(TEXEL),
      lights: SCENE.lights,
      roughness: SCENE.roughness,
      exposure: SCENE.exposure,
    }),
  );
  near(LESSON_SHADERS.phong(withTexels(FRAG), SCENE), expect, 0, 'phong');
});

test('lesson-shading.js: normalMapping with a texel of exactly 0.5 keeps N, and otherwise tilts along T and B', () => {
  const frame = { T: [1, 0, 0], B: [0, 1, 0], N: [0, 0, 1] };
  near(mappedNormal(frame, [0.5, 0.5, 0.5], 4), [0, 0, 1], 0, 'blank texel');
  // x + 0.25 along T; y stored down (DirectX), so green 0.25 is +y; bumpiness 2 doubles both.
  const n = mappedNormal(frame, [0.75, 0.25, 1], 2);
  const l = Math.hypot(0.5, 0.5, 0.5);
  near(n, [0.5 / l, 0.5 / l, 0.5 / l], 1e-12, 'tilted');
  const flat = LESSON_SHADERS.normalMapping(withTexels({ ...FRAG, T: [1, 0, 0], B: [0, 1, 0], n: [0, 0, 1] }, [0.5, 0.5, 0.5]), SCENE);
  near(flat, LESSON_SHADERS.phong(withTexels({ ...FRAG, n: [0, 0, 1] }, [0.5, 0.5, 0.5]), SCENE), 1e-12, 'flat map = phong');
});

test('lesson-shading.js: envMapping looks up reflect(v, n) as it is', () => {
  let asked;
  const frag = { p: [0, 0, -5], n: [1, 0, 1], textureCube: (name, d) => ((asked = [name, d]), TEXEL) };
  assert.deepEqual(LESSON_SHADERS.envMapping(frag, SCENE), TEXEL);
  // v = (0, 0, -1), n = (1, 0, 1)/sqrt 2: r = v - 2 (n.v) n = (1, 0, 0), looked up unchanged.
  assert.equal(asked[0], 'envMap');
  near(asked[1], [1, 0, 0], 1e-15, 'direction');
});

// The layer's copy of the files (copyCubeMap), on 2x1 faces (left texel, right texel) named after their file:
// each face of the copy is the file of its SOURCE face, left and right swapped.
const FILE_FACES = Object.fromEntries(
  FACES.map((f, k) => [f, { width: 2, height: 1, data: new Uint8Array([k, 0, 0, 255, k, 1, 0, 255]) }]),
);
const COPY_TABLE = [
  ['posx', 'negx'],
  ['negx', 'posx'],
  ['posy', 'posy'],
  ['negy', 'negy'],
  ['posz', 'posz'],
  ['negz', 'negz'],
];
for (const [face, file] of COPY_TABLE) {
  test(`cube-map.js: the copy's ${face} is ${file}.jpg mirrored left to right`, () => {
    const { data } = threeOrientation(FILE_FACES)[face];
    assert.deepEqual([...data], [FACES.indexOf(file), 1, 0, 255, FACES.indexOf(file), 0, 0, 255]);
  });
}

// What three.js's flip means: the copy along d is the files along (-d.x, d.y, d.z), in and
// between faces (the bilinear footprint crosses edges the same way mirrored).
const COPY_DIRECTIONS = [
  [1, 0.1, -0.2],
  [-1, 0.3, 0.4],
  [0.2, 0.9, -0.3],
  [-0.3, -0.8, 0.1],
  [0.25, -0.2, 0.9],
  [-0.4, 0.1, -0.7],
  [0.6, 0.6, 0.2],
];
const GRADIENT = Object.fromEntries(
  FACES.map((f, k) => [
    f,
    image(Array.from({ length: 4 }, (_, j) => Array.from({ length: 4 }, (_, i) => [40 * k + 10 * i, 60 * j, 255 - 30 * k]))),
  ]),
);
for (const d of COPY_DIRECTIONS) {
  test(`cube-map.js: the copy along (${d}) is the files along (${[-d[0], d[1], d[2]]})`, () => {
    near(sampleCube(threeOrientation(GRADIENT), d), sampleCube(GRADIENT, [-d[0], d[1], d[2]]), 1e-12, 'flip');
  });
}

test('lesson-shading.js: a vanished normal falls back to the triangle normal; none at all has no value', () => {
  const frag = withTexels({ ...FRAG, n: [0, 0, 0], dpdx: [0.01, 0, 0], dpdy: [0, 0.01, 0] });
  near(LESSON_SHADERS.phong(frag, SCENE), LESSON_SHADERS.phong(withTexels({ ...FRAG, n: [0, 0, 1] }), SCENE), 1e-12, 'face normal');
  assert.equal(LESSON_SHADERS.phong(withTexels({ ...FRAG, n: [0, 0, 0] }), SCENE), null);
  assert.equal(mirrorLookup({ p: FRAG.p, n: [0, 0, 0] }), null);
});

for (const lesson of Object.keys(LESSON_SHADERS)) {
  test(`lesson-shading.js: ${lesson}'s LESSON_LOOKUPS are the lookups its shader makes, in order`, () => {
    const made = [];
    const frag = {
      ...FRAG,
      texture2D: (name, uv) => (made.push([name, uv]), TEXEL),
      textureCube: (name, d) => (made.push([name, d]), TEXEL),
    };
    LESSON_SHADERS[lesson](frag, SCENE);
    assert.deepEqual(made, LESSON_LOOKUPS[lesson](FRAG));
  });
}

const base64 = (floats) => Buffer.from(Float32Array.from(floats).buffer).toString('base64');
test('float-pass.js: decoding, coverage (w = 1), NaN/Inf counts and window-y-up derivatives', () => {
  // 2x2, rows top first: top row covered, bottom-left covered, bottom-right not.
  const position = [0, 1, -5, 1, 1, 1, -5, 1, 0, 0, -5, 1, 0, 0, 0, 0];
  const pass = decodePass({
    width: 2,
    height: 2,
    data: { position: base64(position), color: base64([NaN, 0, 0, 1, Infinity, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]) },
  });
  assert.deepEqual(Array.from(decodeFloat32(base64([1.5, -2, 0, 1]))), [1.5, -2, 0, 1]);
  assert.deepEqual(Array.from(coverageMask(pass)), [1, 1, 1, 0]);
  const report = nonFinite(pass);
  assert.deepEqual([report.color.nan, report.color.inf, report.color.pixels, report.position.nan], [1, 1, 2, 0]);
  assert.deepEqual(report.color.first[0], { x: 0, y: 0, value: ['NaN', '0', '0', '1'] });
  // Pixel (0, 1), bottom-left: dx toward (1, 1) is not covered, so (0, 1) - ... falls back to none
  // on the right and uses the left neighbour, which does not exist: no dx. Pixel (0, 0): dx = +x,
  // dy = the row above, which does not exist, so the row below: p(0,0) - p(0,1) = +y.
  assert.equal(screenDerivatives(pass, pass.buffers.position, coverageMask(pass), 2), null);
  assert.deepEqual(screenDerivatives(pass, pass.buffers.position, coverageMask(pass), 0), { dx: [1, 0, 0], dy: [0, 1, 0] });
  assert.throws(() => decodePass({ width: 3, height: 3, data: { position: base64(position) } }), /reference\/float-pass/);
});

test('page-reference.js: each covered pixel shaded from its varyings; mipmap lambda from the uv derivatives', () => {
  // 4x4 pixels, all covered; uv grows 2 texels of an 8x8 texture per pixel in x: lambda 1.
  const W = 4,
    tex = image(Array.from({ length: 8 }, (_, y) => Array.from({ length: 8 }, (_, x) => [32 * x, 32 * y, 0])));
  const fill = (f) => base64(Array.from({ length: W * W }, (_, i) => f(i % W, Math.floor(i / W))).flat());
  const pass = decodePass({
    width: W,
    height: W,
    data: {
      position: fill(() => [0, 0, -1, 1]),
      uv: fill((x, y) => [(2 * x + 0.5) / 8, (y + 0.5) / 8, 0, 1]),
      'uv.dx': fill(() => [2 / 8, 0, 0, 1]),
      'uv.dy': fill(() => [0, -1 / 8, 0, 1]),
    },
  });
  const scene = { diffuse: tex };
  const mip = renderReference({ lesson: 'simpleTexture', pass, scene });
  const bil = renderReference({ lesson: 'simpleTexture', pass, scene, filter: 'bilinear' });
  const i = 5; // pixel (1, 1)
  const uv = [(2 + 0.5) / 8, 1.5 / 8];
  near(
    Array.from(mip.values.subarray(3 * i, 3 * i + 3)),
    sampleMipmapped(tex, ...uv, 1).map((x) => 255 * x),
    1e-9,
    'mipmap',
  );
  near(
    Array.from(bil.values.subarray(3 * i, 3 * i + 3)),
    sampleBilinear(tex, ...uv).map((x) => 255 * x),
    1e-9,
    'bilinear',
  );
  const level0 = renderReference({ lesson: 'simpleTexture', pass, scene: { diffuse: { ...tex, mipmapped: false } } });
  assert.deepEqual(level0.values, bil.values, 'a texture without mipmaps (LinearFilter) is sampled at level 0');
  assert.deepEqual(Array.from(mip.mask), [0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0], 'eroded by one pixel');
  const only = renderReference({
    lesson: 'simpleTexture',
    pass,
    scene,
    only: Uint8Array.from({ length: 16 }, (_, k) => (k === 3 ? 1 : 0)),
  });
  assert.deepEqual(
    Array.from(only.values).map((v, k) => Number.isNaN(v) === (Math.floor(k / 3) !== 3)),
    Array(48).fill(true),
    '`only` shades one pixel',
  );
  assert.throws(() => renderReference({ lesson: 'phong', pass, scene }), /reference\/page-reference: phong needs normal/);
  assert.throws(() => renderReference({ lesson: 'toon', pass, scene }), /unknown lesson 'toon'/);
});

test("heatmap.js: 0, 1, 2, 3 and >= 4 LSB take the ramp's colours; pixels not compared are dim grey; a legend strip", () => {
  const actual = {
    width: 6,
    height: 1,
    data: Uint8Array.from([10, 0, 0, 255, 11, 0, 0, 255, 12, 0, 0, 255, 13, 0, 0, 255, 19, 0, 0, 255, 90, 90, 90, 255]),
  };
  const reference = Float64Array.from([10, 0, 0, 10, 0, 0, 10, 0, 0, 10, 0, 0, 10, 0, 0, 0, 0, 0]);
  const mask = Uint8Array.from([1, 1, 1, 1, 1, 0]);
  assert.deepEqual(Array.from(lsbMap(actual, reference, mask)), [0, 1, 2, 3, 9, -1]);
  const heat = heatmapImage(actual, reference, mask);
  assert.equal(heat.height, 1 + 12);
  const px = (i) => Array.from(heat.data.subarray(4 * i, 4 * i + 3));
  assert.deepEqual([0, 1, 2, 3, 4].map(px), RAMP);
  assert.deepEqual(px(5), [15, 15, 15]);
});

test('fixtures.js: scaleObj scales v lines only; collapseUvs sets every vt', () => {
  const obj = 'v 1 2 3\nvt 0.1 0.2\nvn 0 0 1\nf 1/1/1 1/1/1 1/1/1\n';
  assert.equal(scaleObj(obj, 1e-4), 'v 0.0001 0.0002 0.00030000000000000003\nvt 0.1 0.2\nvn 0 0 1\nf 1/1/1 1/1/1 1/1/1\n');
  assert.equal(collapseUvs(obj), 'v 1 2 3\nvt 0.5 0.5\nvn 0 0 1\nf 1/1/1 1/1/1 1/1/1\n');
  assert.throws(() => collapseUvs('v 0 0 0\n'), /accuracy\/fixtures/);
});

test('report.js: one line per scene, the envMapping rows also against three', () => {
  const s = { pixels: 10, maxLsb: 1, meanLsb: 0.01, overOneShare: 0 };
  const text = formatReport([
    { page: 'phong', scene: 'default', shader: s, canvas: s, msaa: s, minified: 0 },
    { page: 'envMapping', scene: 'default', shader: s, canvas: s, msaa: s, minified: null, three: { canvas: s, shader: s, reference: s } },
  ]);
  assert.match(text, /^page +scene +pixels +shader max/);
  assert.match(text, /phong +default +10 +1 +0\.0100/);
  assert.match(text, /against three\.js's MeshPhongMaterial/);
});
