// The self-check where students are: the kit built with its Chromium references, its lesson pages
// solved, and the hand-in page's full check run in Firefox (from the engines list). Every public
// scene must match: Firefox is another renderer than the references', so the page holds it to
// the calibrated cross-renderer limits (the metric's limitsFor; the calibration test
// shows the wrong variants still fail under them), and says so in each verdict, with the renderer
// it measured. FIREFOX_GL=softpipe runs it on Mesa softpipe (the Firefox launcher). Run by
// firefox.test.js, on its Firefox (shared-labs).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { engines } from '../../infra/engines.js';
import { REPO_ROOT } from '../../infra/browser.js';
import { labContext } from '../../infra/open-page.js';
import { buildKit, KIT_NAME } from '../../course/kit/build.js';
import { MADE_BY } from '../../course/grade/references.js';
import { keptReferenceSet } from '../harness/drawn-once.js';
import { sharedLab } from '../harness/shared-labs.js';
import { DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { readKitPages } from '../../course/kit/pages.js';
import { LESSONS } from '../../lesson/pages.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';

const noFirefox = !engines().includes('firefox') && 'Firefox is not among the engines here (infra/engines.js)';
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-firefox-handin-'));
const kitDir = path.join(tmp, KIT_NAME);
const SCENE_COUNT = Object.values(JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8')).pages).flat().length;
let firefox;

before(async () => {
  if (noFirefox) return;
  // One render worker, as the kit's own test builds its kit: the same drawing, made once for both.
  await buildKit({
    root: REPO_ROOT,
    out: tmp,
    renderReferences: (dir) => keptReferenceSet({ root: REPO_ROOT, sceneFiles: [DEFAULT_SCENES], dir, jobs: 1 }),
  });
  const { solution } = readKitPages(REPO_ROOT);
  for (const page of LESSONS) {
    const file = path.join(kitDir, page);
    fs.writeFileSync(file, replaceShaders(fs.readFileSync(file, 'utf8'), shaderSources(solution[page])));
  }
  firefox = await sharedLab({ engine: 'firefox', root: kitDir });
});
after(async () => {
  await firefox?.close();
  fs.rmSync(tmp, { recursive: true, force: true });
});

test('firefox: a solved kit passes every public scene of the self-check', { skip: noFirefox }, async () => {
  const madeBy = JSON.parse(fs.readFileSync(path.join(kitDir, 'handin/references', MADE_BY), 'utf8'));
  assert.match(madeBy.renderer, /SwiftShader/, 'the references record the renderer that drew them');
  const page = await (await labContext(firefox.browser)).newPage();
  try {
    await page.goto(`${firefox.baseUrl}/handin/index.html`);
    await page.waitForFunction(() => window.handin !== undefined);
    await page.evaluate(() => window.handin.ready);
    await page.click('#check');
    await page.waitForFunction(
      (n) => document.querySelectorAll('.scene figcaption').length === n && !document.querySelector('#status li'),
      { timeout: 300_000 },
      SCENE_COUNT,
    );
    const verdicts = await page.$$eval('.scene figcaption', (list) => list.map((f) => f.textContent));
    assert.equal(verdicts.length, SCENE_COUNT);
    assert.deepEqual(
      verdicts.filter((v) => !/matches/.test(v)),
      [],
      'scenes that do not match',
    );
    const renderer = await page.$eval('#renderer', (e) => e.textContent);
    assert.ok(/calibrated limit/.test(renderer) && /(llvm|soft)pipe/.test(renderer), `Firefox is another renderer, said once: ${renderer}`);
  } finally {
    await page.close();
  }
});
