import { test } from 'node:test';
import assert from 'node:assert/strict';
import { findSpeckles } from '../harness/speckles.js';
import { encodePng } from '../harness/compare.js';

function image(fill, pixels = []) {
  const width = 8;
  const height = 8;
  const data = Buffer.alloc(width * height * 4);
  for (let i = 0; i < width * height; i++) data.set([...fill, 255], i * 4);
  for (const [x, y, rgb] of pixels) data.set([...rgb, 255], (y * width + x) * 4);
  return encodePng({ width, height, data });
}

const CASES = [
  ['a black pixel inside a lit surface is a speckle', image([150, 120, 90], [[4, 4, [0, 0, 0]]]), [[4, 4]]],
  ['a lit surface alone has none', image([150, 120, 90]), []],
  ['a black pixel in a dark region is shading, not a speckle', image([20, 15, 10], [[4, 4, [0, 0, 0]]]), []],
  [
    'two adjacent black pixels are a shape, not a speckle',
    image(
      [150, 120, 90],
      [
        [4, 4, [0, 0, 0]],
        [5, 4, [0, 0, 0]],
      ],
    ),
    [],
  ],
];

for (const [name, png, expected] of CASES) {
  test(`findSpeckles: ${name}`, () => assert.deepEqual(findSpeckles(png), expected));
}
