// The float64 reference renderer against the pages, on the default scenes
// of the accuracy run (ACCURACY_SCENES), with the accuracy goals (README, "Accuracy and speed"):
// - phong and normalMapping: the page's shader output (its float colour target, rounded to bytes
//   as the canvas stores them) within 1 LSB of the reference at every compared pixel and within
//   0.1 LSB on average;
// - envMapping: the page within 1 LSB of three.js's own envMap material (canvas and float), and
//   the reference close to both.
// The canvas (4x MSAA) is reported, not bounded: where an edge between two triangles crosses a
// pixel it resolves two fragments with different mip levels (the accuracy README); what the
// canvas adds is bounded by comparing it with the page's own float target, which needs no model.
// Run by pass.test.js, on its Chromium (shared-labs): a launch saved.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { sharedLab } from '../harness/shared-labs.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { openPage } from '../../infra/open-page.js';
import { measureScene } from '../../research/accuracy/run.js';
import { ACCURACY_SCENES, GOALS } from '../../research/accuracy/scenes.js';

const scene = (page, name) => ACCURACY_SCENES.find((s) => s.page === page && s.name === name);
const describe = (s) =>
  `max ${s.maxLsb} LSB, mean ${s.meanLsb.toFixed(4)} LSB, ${(100 * s.overOneShare).toFixed(2)}% over 1 LSB (${s.pixels} pixels)` +
  (s.worst ? `; worst at (${s.worst.x}, ${s.worst.y}): ${s.worst.actual} vs ${s.worst.reference}` : '');

// size: the goal scenes at the size of tests/pages; the magnified one smaller (it fills the view).
const CASES = [
  { page: 'phong', name: 'default', size: '512x512', minPixels: 15_000, goal: true, canvasMax: 1 },
  { page: 'normalMapping', name: 'default', size: '512x512', minPixels: 15_000, goal: true },
  { page: 'normalMapping', name: 'close', size: '256x256', minPixels: 50_000, goal: true },
  { page: 'envMapping', name: 'default', size: '512x512', minPixels: 15_000, three: true },
];

let lab;
before(async () => {
  lab = await sharedLab({ imports: RESEARCH_ENTRY });
});

for (const { page, name, size, minPixels, goal, three, canvasMax } of CASES) {
  const { params, about } = scene(page, name);
  test(`${page}/${name} (${about}, ${size}) against the float64 reference`, async (t) => {
    const opened = await openPage(lab, `${page}.html`, { size, axes: 0, ...params });
    try {
      const row = await measureScene(opened, { page, name });
      t.diagnostic(`shader: ${describe(row.shader)}`);
      t.diagnostic(
        `canvas: ${describe(row.canvas)}; canvas vs float target: max ${row.msaa.maxLsb} LSB; minified ${row.minified === null ? '-' : `${(100 * row.minified).toFixed(1)}%`}`,
      );
      t.diagnostic(`heatmaps: ${Object.values(row.heatmaps).join(', ')}`);
      assert.ok(row.shader.pixels >= minPixels, `only ${row.shader.pixels} pixels compared (need >= ${minPixels})`);
      assert.equal(row.undefinedPixels, 0, 'the reference has a value at every covered pixel');
      if (goal) {
        assert.ok(row.shader.maxLsb <= GOALS.maxLsb, `${page}/${name}: ${describe(row.shader)}`);
        assert.ok(row.shader.meanLsb <= GOALS.meanLsb, `${page}/${name}: ${describe(row.shader)}`);
      }
      if (canvasMax !== undefined) assert.ok(row.canvas.maxLsb <= canvasMax, `canvas: ${describe(row.canvas)}`);
      if (three) {
        t.diagnostic(
          `three's envMap: canvas ${describe(row.three.canvas)}; float ${describe(row.three.shader)}; reference vs three ${describe(row.three.reference)}`,
        );
        assert.equal(row.three.lights, 0, "nothing but the environment may reach three's output");
        assert.ok(row.three.canvas.maxLsb <= GOALS.maxLsb, `canvas vs three: ${describe(row.three.canvas)}`);
        assert.ok(row.three.shader.maxLsb <= GOALS.maxLsb, `float vs three: ${describe(row.three.shader)}`);
        // The reference's cube-map model (seamless bilinear, SwiftShader's LOD) is not exact
        // at every face edge: a few pixels of a few LSB (the measured figures: bench RESULTS,
        // "Accuracy at cube-map face edges").
        assert.ok(
          row.three.reference.maxLsb <= 4 && row.three.reference.overOneShare <= 0.001,
          `reference vs three: ${describe(row.three.reference)}`,
        );
        assert.ok(row.shader.meanLsb <= GOALS.meanLsb, `reference vs page: ${describe(row.shader)}`);
      }
    } finally {
      await opened.close();
    }
  });
}
