// The calibration judged again from a run's renders (calibrate --from): made-up renders on one
// scene in two setups, read back as calibrate would have judged them, no browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { encodePng } from '../../infra/png.js';
import { replayCalibration } from '../../course/grade/calibration-replay.js';

const SIZE = 64;
// A disc of `rgb` on the clear colour, so the comparison across renderers has a mesh to compare.
function disc(rgb) {
  const data = new Uint8Array(SIZE * SIZE * 4);
  for (let p = 0; p < SIZE * SIZE; p++) {
    const [x, y] = [(p % SIZE) - SIZE / 2, Math.floor(p / SIZE) - SIZE / 2];
    data.set([...(x * x + y * y < (SIZE / 3) ** 2 ? rgb : [0x70, 0x70, 0x80]), 255], p * 4);
  }
  return { width: SIZE, height: SIZE, data };
}

test('calibrate --from judges and names the renders a run wrote, in the terms of each setup', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'calibration-replay-'));
  try {
    const sceneFile = path.join(dir, 'scenes.json');
    fs.writeFileSync(
      sceneFile,
      JSON.stringify({ size: `${SIZE}x${SIZE}`, pages: { phong: [{ name: 'default', points: 1, params: {} }] } }),
    );
    // The solution grey; no 1/r² darker in both setups; aa=0 draws the solution a level off.
    const renders = {
      chromium: { solution: [120, 120, 120], 'phong-no-inverse-square': [60, 60, 60] },
      'chromium aa=0': { solution: [121, 120, 120], 'phong-no-inverse-square': [61, 60, 60] },
    };
    for (const [setup, images] of Object.entries(renders)) {
      const at = path.join(dir, 'images', setup, 'phong', 'default');
      fs.mkdirSync(at, { recursive: true });
      for (const [name, rgb] of Object.entries(images)) fs.writeFileSync(path.join(at, `${name}.png`), encodePng(disc(rgb)));
    }
    const { setups, rows, naming } = replayCalibration({ dir: path.join(dir, 'images'), sceneFile });
    assert.deepEqual(setups, ['chromium', 'chromium aa=0']);
    const row = (setup, candidate) => rows.find((r) => r.engine === setup && r.candidate === candidate);
    assert.equal(row('chromium', 'solution').pass, true);
    assert.equal(row('chromium', 'solution').limits.across, undefined, "the references' own setup: the grader's rule");
    assert.equal(row('chromium aa=0', 'solution').limits.across, true, 'any other: across renderers');
    assert.equal(row('chromium aa=0', 'solution').pass, true);
    assert.equal(row('chromium aa=0', 'phong-no-inverse-square').meant, true);
    assert.equal(row('chromium aa=0', 'phong-no-inverse-square').pass, false);
    assert.deepEqual(
      naming.map((r) => [r.engine, r.candidate, r.verdict]),
      [
        ['chromium', 'phong-no-inverse-square', 'right'],
        ['chromium aa=0', 'phong-no-inverse-square', 'right'],
      ],
    );
    assert.throws(() => replayCalibration({ dir: path.join(dir, 'none'), sceneFile }), /holds no "chromium" renders/);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
