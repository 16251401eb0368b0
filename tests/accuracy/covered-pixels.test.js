// packCovered and its inverse in decodePass: a quantity packed to the covered pixels comes back
// as the very buffer it was, bit for bit, and one that is not clear outside the coverage is sent
// whole.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { packCovered } from '../../research/page/covered-pixels.js';
import { decodePass } from '../../research/reference/float-pass.js';

const W = 4,
  H = 3,
  N = W * H;
const COVERED = new Set([1, 2, 5, 6, 10]);
/** An RGBA buffer: `inside(i)` at covered pixels, `outside(i)` elsewhere. */
function buffer(inside, outside = () => [0, 0, 0, 0]) {
  const b = new Float32Array(4 * N);
  for (let i = 0; i < N; i++) b.set(COVERED.has(i) ? inside(i) : outside(i), 4 * i);
  return b;
}
const base64 = (typed) => Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength).toString('base64');
const roundTrip = (buffers) => {
  const { buffers: sent, coverage, packed } = packCovered(buffers, N);
  const data = Object.fromEntries(Object.entries(sent).map(([q, b]) => [q, base64(b)]));
  return { packed, decoded: decodePass({ width: W, height: H, data, coverage: coverage && base64(coverage), packed }).buffers };
};

const CASES = [
  {
    name: 'geometry packed, colour whole',
    buffers: {
      position: buffer((i) => [i, -i, 0.5, 1]),
      normal: buffer(() => [0, NaN, -0, 1]),
      color: buffer(
        (i) => [i / N, 1, 0, 1],
        () => [0.4, 0.4, 0.5, 1],
      ),
    },
    packed: ['position', 'normal'],
  },
  {
    name: 'a quantity with -0 outside the coverage is sent whole',
    buffers: {
      position: buffer((i) => [i, 1, 2, 1]),
      'uv.dx': buffer(
        () => [1e-3, 0, 0, 1],
        (i) => (i === 0 ? [-0, 0, 0, 0] : [0, 0, 0, 0]),
      ),
    },
    packed: ['position'],
  },
  {
    name: 'a NaN outside the coverage is kept',
    buffers: {
      position: buffer((i) => [i, 1, 2, 1]),
      uv: buffer(
        () => [0.5, 0.5, 0, 1],
        (i) => (i === 11 ? [NaN, 0, 0, 0] : [0, 0, 0, 0]),
      ),
    },
    packed: ['position'],
  },
  {
    name: 'colour alone: nothing to pack',
    buffers: {
      color: buffer(
        () => [1, 0, 0, 1],
        () => [0, 0, 1, 1],
      ),
    },
    packed: [],
  },
];

for (const { name, buffers, packed } of CASES) {
  test(`covered pixels: ${name}`, () => {
    const result = roundTrip(buffers);
    assert.deepEqual(result.packed, packed);
    for (const [q, b] of Object.entries(buffers)) {
      assert.ok(Buffer.from(result.decoded[q].buffer).equals(Buffer.from(b.buffer)), `${q} is not the buffer it was, bit for bit`);
    }
  });
}
