// The grading metric (README "Grading metric") on synthetic images.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { compareImages, diffImage, PIXEL_THRESHOLD, MAX_OFF_SHARE, MAX_MEAN_DIFF } from '../../lesson/metric.js';
import { compareAcrossRenderers, compareFor, limitsFor, ACROSS_RENDERERS } from '../../lesson/metric-across.js';

const BG = [112, 112, 128];

function image(width, height, paint = () => BG) {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) data.set([...paint(x, y), 255], (y * width + x) * 4);
  }
  return { width, height, data };
}

// A disc of radius r at (cx, cy) in `color`, as a stand-in for a rendered sphere.
const disc = (cx, cy, r, color) => (x, y) => ((x - cx) ** 2 + (y - cy) ** 2 <= r * r ? color : BG);

const reference = image(64, 64, disc(32, 32, 20, [200, 180, 160]));

const CASES = [
  { name: 'identical images', actual: () => image(64, 64, disc(32, 32, 20, [200, 180, 160])), pass: true, off: 0, mean: 0 },
  { name: 'shifted by one pixel (anti-aliasing)', actual: () => image(64, 64, disc(33, 32, 20, [200, 180, 160])), pass: true, off: 0 },
  { name: 'a few levels off everywhere (rounding)', actual: () => image(64, 64, disc(32, 32, 20, [201, 179, 160])), pass: true },
  { name: 'shifted by three pixels', actual: () => image(64, 64, disc(35, 32, 20, [200, 180, 160])), pass: false },
  { name: 'the object a different colour', actual: () => image(64, 64, disc(32, 32, 20, [150, 180, 160])), pass: false },
  { name: 'the object missing (a shader that does not compile)', actual: () => image(64, 64), pass: false },
  // A thin extra feature is only seen from the student's side: both directions are needed.
  {
    name: 'an extra one-pixel line',
    actual: () => image(64, 64, (x, y) => (x === 5 ? [255, 255, 255] : disc(32, 32, 20, [200, 180, 160])(x, y))),
    pass: false,
  },
];

for (const { name, actual, pass, off, mean } of CASES) {
  test(`compareImages: ${name}`, () => {
    const result = compareImages(reference, actual());
    assert.equal(result.pass, pass, `offShare ${result.offShare}, meanDiff ${result.meanDiff}`);
    if (off !== undefined) assert.equal(result.offShare, off);
    if (mean !== undefined) assert.equal(result.meanDiff, mean);
    assert.equal(result.reason === '', pass);
  });
}

test('compareImages: different sizes are an explicit failure, not a crash', () => {
  const result = compareImages(reference, image(32, 64));
  assert.equal(result.pass, false);
  assert.equal(result.sizeMismatch, true);
  assert.match(result.reason, /image size 32x64 differs from the reference's 64x64/);
});

test('compareImages: the thresholds are the named constants, and limits can be passed', () => {
  assert.ok(PIXEL_THRESHOLD > 0 && MAX_OFF_SHARE > 0 && MAX_MEAN_DIFF > 0);
  const slightly = image(64, 64, disc(32, 32, 20, [200 + PIXEL_THRESHOLD + 1, 180, 160]));
  assert.equal(compareImages(reference, slightly).pass, false, 'a disc off by just over the threshold fails');
  assert.equal(compareImages(reference, slightly, { pixelThreshold: PIXEL_THRESHOLD + 1, maxMeanDiff: 255 }).pass, true);
});

test('diffImage marks off pixels in red, same size as the reference', () => {
  const result = compareImages(reference, image(64, 64));
  const picture = diffImage(reference, result.diffs);
  assert.equal(picture.data.length, 64 * 64 * 4);
  const centre = (32 * 64 + 32) * 4;
  assert.ok(picture.data[centre] > 128 && picture.data[centre + 1] === 0, 'the missing disc shows red');
});

// Another renderer: what the handout leaves open must cost nothing, what a wrong shader changes
// must still fail. `aliased`: the disc without multisampling; `smooth`: the same disc with its
// outline blended over two pixels, as 4x multisampling draws it; `textured`: a fine checker on
// the disc that a renderer with another sampler draws blurred.
const smoothDisc = (cx, cy, r, color) => (x, y) => {
  const t = Math.min(1, Math.max(0, r + 0.5 - Math.hypot(x - cx, y - cy)));
  return color.map((c, i) => Math.round(t * c + (1 - t) * BG[i]));
};
const checker = (cx, cy, r, blur) => (x, y) => {
  if ((x - cx) ** 2 + (y - cy) ** 2 > r * r) return BG;
  const v = (x + y) % 2 ? 200 : 120;
  const c = blur ? 160 : v;
  return [c, c, c];
};
const across = image(64, 64, disc(32, 32, 20, [200, 180, 160]));
const ACROSS_CASES = [
  { name: 'the same image', actual: () => image(64, 64, disc(32, 32, 20, [200, 180, 160])), pass: true, off: 0 },
  {
    name: 'multisampled outline against an aliased one',
    actual: () => image(64, 64, smoothDisc(32, 32, 20, [200, 180, 160])),
    pass: true,
    off: 0,
  },
  { name: 'the outline one pixel over', actual: () => image(64, 64, disc(33, 32, 20, [200, 180, 160])), pass: true, off: 0 },
  { name: 'rounding everywhere', actual: () => image(64, 64, disc(32, 32, 20, [203, 177, 160])), pass: true },
  {
    name: 'another texture filter (fine detail blurred)',
    reference: () => image(64, 64, checker(32, 32, 20, false)),
    actual: () => image(64, 64, checker(32, 32, 20, true)),
    pass: true,
    off: 0,
  },
  { name: 'the object a different colour', actual: () => image(64, 64, disc(32, 32, 20, [150, 180, 160])), pass: false },
  { name: 'the object missing', actual: () => image(64, 64), pass: false },
  {
    name: 'the object twelve pixels over (a wrong transform)',
    actual: () => image(64, 64, disc(44, 32, 20, [200, 180, 160])),
    pass: false,
  },
];
for (const { name, reference: ref = () => across, actual, pass, off } of ACROSS_CASES) {
  test(`compareAcrossRenderers: ${name}`, () => {
    const result = compareAcrossRenderers(ref(), actual());
    assert.equal(result.pass, pass, `offShare ${result.offShare}, meanDiff ${result.meanDiff}`);
    if (off !== undefined) assert.equal(result.offShare, off);
    assert.equal(result.diffs.length, 64 * 64, 'one difference a pixel, for diffImage');
  });
}

test('compareAcrossRenderers: different sizes are an explicit failure', () => {
  const result = compareAcrossRenderers(across, image(32, 64));
  assert.equal(result.pass, false);
  assert.equal(result.sizeMismatch, true);
});

const LIMIT_CASES = [
  { name: "the references' renderer, multisampled", args: ['SwiftShader', 'SwiftShader', { antialias: true }], across: false },
  { name: "the references' renderer without multisampling", args: ['SwiftShader', 'SwiftShader', { antialias: false }], across: true },
  { name: 'another renderer', args: ['SwiftShader', 'llvmpipe, or similar'], across: true },
  { name: "no record of the references' renderer", args: [null, 'SwiftShader'], across: true },
];
for (const { name, args, across: isAcross } of LIMIT_CASES) {
  test(`limitsFor: ${name}`, () => {
    const limits = limitsFor(...args);
    assert.deepEqual(limits, isAcross ? ACROSS_RENDERERS : {});
    // compareFor takes the grader's rule for {} (an aliased outline fails it) and the
    // comparison across renderers otherwise (it passes).
    const aliased = image(64, 64, smoothDisc(32, 32, 20, [200, 180, 160]));
    assert.equal(compareFor(across, aliased, limits).pass, isAcross);
  });
}
