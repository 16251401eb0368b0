import { test } from 'node:test';
import assert from 'node:assert/strict';
import { orbitKey, ORBIT_STEP, ZOOM_STEP } from '../../js/canvas-keys.js';

const close = (a, b) => a.every((x, i) => Math.abs(x - b[i]) < 1e-12);
const turn = (angle, [x, y, z]) => [x * Math.cos(angle) + z * Math.sin(angle), y, -x * Math.sin(angle) + z * Math.cos(angle)];

const CASES = [
  // key, offset (camera − target), limits, expected offset
  [
    'ArrowRight turns the camera right around the target (as a drag to the left)',
    'ArrowRight',
    [0, 0, 4],
    {},
    turn(-ORBIT_STEP, [0, 0, 4]),
  ],
  ['ArrowLeft turns it back', 'ArrowLeft', turn(-ORBIT_STEP, [0, 0, 4]), {}, [0, 0, 4]],
  ['+ moves closer', '+', [0, 0, 4], {}, [0, 0, 4 / ZOOM_STEP]],
  ['− moves farther, up to maxDistance', '-', [0, 0, 4], { maxDistance: 4.2 }, [0, 0, 4.2]],
  ['ArrowUp near the pole stops short of it', 'ArrowUp', [0, 4, 1e-9], {}, null],
];

for (const [name, key, offset, limits, expected] of CASES) {
  test(`orbitKey: ${name}`, () => {
    const got = orbitKey(key, offset, limits);
    assert.ok(Math.abs(Math.hypot(...got) - (expected ? Math.hypot(...expected) : 4)) < 1e-12);
    if (expected) assert.ok(close(got, expected), `${got} vs ${expected}`);
    else assert.ok(got[1] < 4 && got[1] > 3.99, `${got}: the camera passed the pole`);
  });
}

test('orbitKey: a key that is not an orbit key moves nothing', () => {
  assert.equal(orbitKey('a', [0, 0, 4]), null);
});
