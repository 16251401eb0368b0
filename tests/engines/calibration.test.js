// The grading metric, calibrated on every engine here (calibrate, the same run as npm run
// calibrate): in each engine the solution and its correct rewrites pass every public scene
// against the Chromium references the self-check ships, and every wrong variant fails each scene
// meant to catch it, under the limits the self-check applies to that renderer (the metric's
// limitsFor: the grader's own on the references' renderer, the calibrated cross-renderer ones
// elsewhere), and the self-check names each wrong variant as itself from the kit's signatures.
// The tables go to calibration.md in the engines' test output.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { engines } from '../../infra/engines.js';
import { REPO_ROOT } from '../../infra/browser.js';
import { calibrate, SETUPS, setupsFor } from '../../course/grade/calibration.js';
import { calibrationSummary, calibrationTable } from '../../course/grade/calibration-table.js';
import { namingTable } from '../../course/grade/calibration-naming.js';
import { MAX_OFF_SHARE } from '../../lesson/metric.js';
import { ACROSS_RENDERERS } from '../../lesson/metric-across.js';

// The setups of SETUPS on the engines here that the suite can afford: Chromium with and without
// multisampling and Firefox on llvmpipe. Firefox without multisampling and on softpipe cost too
// much of the suite's wall clock (bench RESULTS, "Calibration setups"), so they run in npm run
// calibrate (--setups all) and with CALIBRATION_SETUPS=all; CALIBRATION_SETUPS=NAME,... runs only those.
const IN_SUITE = ['chromium', 'chromium aa=0', 'firefox'];
const wanted = process.env.CALIBRATION_SETUPS;
const setups = SETUPS.filter((s) => engines().includes(s.engine)).filter((s) =>
  wanted === 'all' ? true : setupsFor(wanted ? wanted.split(',') : IN_SUITE).includes(s),
);
const here = setups.map((s) => s.name);
let result;

before(async () => {
  // naming: what the self-check names each wrong variant, from the signatures of its references'
  // renders (among these variants; npm run calibrate names every entry and sets among all of them).
  result = await calibrate({ setups, naming: true });
  const out = path.join(REPO_ROOT, 'tests/output/engines');
  fs.mkdirSync(out, { recursive: true });
  fs.writeFileSync(
    path.join(out, 'calibration.md'),
    `${Object.entries(result.versions)
      .map(([e, v]) => `${e} ${v} (${result.renderers[e]})`)
      .join('; ')}\n\n${calibrationTable(result.rows)}\n\n${namingTable(result.naming)}\n`,
  );
});

for (const engine of here) {
  test(`${engine}: correct pages pass every public scene, wrong variants fail the scenes meant to catch them`, (t) => {
    const [summary] = calibrationSummary(result.rows.filter((r) => r.engine === engine));
    t.diagnostic(calibrationTable(result.rows.filter((r) => r.engine === engine)));
    const name = (r) => `${r.page}/${r.scene} ${r.candidate}: ${(100 * r.offShare).toFixed(3)}% off, mean ${r.meanDiff.toFixed(3)}`;
    assert.deepEqual(summary.correctFailing.map(name), [], 'correct pages that fail');
    assert.deepEqual(summary.wrongPassing.map(name), [], 'wrong variants that pass');
    // Chromium with multisampling draws the references itself, so it is held to the grader's rule;
    // any other setup is compared across renderers, with at least 2x to spare on both sides.
    const setup = setups.find((s) => s.name === engine);
    const sameRenderer = result.renderers[engine] === result.renderers.chromium && setup.antialias;
    assert.equal(summary.limits.maxOffShare, sameRenderer ? MAX_OFF_SHARE : ACROSS_RENDERERS.maxOffShare);
    if (!sameRenderer) {
      assert.ok(summary.margins.correct >= 2, `correct pages within ${summary.margins.correct.toFixed(2)}x of the limits`);
      assert.ok(summary.margins.wrong >= 2, `a wrong variant within ${summary.margins.wrong.toFixed(2)}x of the limits`);
    }
    assert.ok(
      result.rows.some((r) => r.engine === engine && !r.correct && r.meant),
      'no wrong variant was drawn',
    );
  });

  test(`${engine}: the self-check names every wrong variant as itself`, () => {
    const named = result.naming.filter((r) => r.engine === engine);
    assert.ok(named.length > 0, 'nothing was named');
    const said = (r) => `${r.candidate} → ${r.named?.map((g) => g.join(' or ')).join(' + ') || 'nothing'}`;
    assert.deepEqual(named.filter((r) => r.verdict !== 'right').map(said), []);
  });
}
