// The page tests' scenes in the second engine: each drawn in Firefox (headful on Xvfb) on a
// warm page through lab.reset, as in Chromium, checked for NaN speckles and compared with the
// committed reference, which Chromium made. Another renderer than the reference's is held to
// the limits calibrated across renderers (OTHER_RENDERER_LIMITS, which the engines' calibration
// test checks), never to the exact rule. The Firefox
// renders and their difference images go to tests/output/engines/scenes/. Run by firefox.test.js,
// on its Firefox (shared-labs).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { engines } from '../../infra/engines.js';
import { REPO_ROOT } from '../../infra/browser.js';
import { openPage, urlValues } from '../../infra/open-page.js';
import { decodePng, encodePng } from '../../infra/png.js';
import { compareImages, diffImage } from '../../lesson/metric.js';
import { OTHER_RENDERER_LIMITS } from '../../lesson/metric-across.js';
import { findSpeckles } from '../harness/speckles.js';
import { sharedLab } from '../harness/shared-labs.js';
import { SCENES as simpleTexture } from '../pages/scenes/simpleTexture.js';
import { SCENES as phong } from '../pages/scenes/phong.js';
import { SCENES as envMapping } from '../pages/scenes/envMapping.js';
import { SCENES as normalMapping } from '../pages/scenes/normalMapping.js';

const PAGES = { simpleTexture, phong, envMapping, normalMapping };
const noFirefox = !engines().includes('firefox') && 'Firefox is not among the engines here (infra/engines.js)';
const OUT = path.join(REPO_ROOT, 'tests/output/engines/scenes');
let firefox;
const warm = {};

before(async () => {
  if (!noFirefox) firefox = await sharedLab({ engine: 'firefox' });
});
after(async () => {
  for (const opened of Object.values(warm)) await opened.close();
});

// One page per lesson at a time: Firefox stops animation frames in a tab behind another.
async function warmPage(page) {
  for (const [other, opened] of Object.entries(warm)) {
    if (other === page) continue;
    await opened.close();
    delete warm[other];
  }
  warm[page] ??= await openPage(firefox, `${page}.html`, {});
  return warm[page];
}

async function render(page, { params = {}, fresh = false }) {
  if (fresh) {
    const opened = await openPage(firefox, `${page}.html`, params);
    try {
      return await opened.snapshot();
    } finally {
      await opened.close();
    }
  }
  const opened = await warmPage(page);
  const errors = await opened.page.evaluate(async (p) => {
    await window.lab.reset(p);
    return window.lab.errors.map(String);
  }, urlValues(params));
  assert.deepEqual(errors, [], 'lab.errors gained errors in this scene');
  return opened.snapshot();
}

for (const [page, scenes] of Object.entries(PAGES)) {
  for (const scene of scenes) {
    test(`firefox: ${page}: ${scene.name}`, { skip: noFirefox }, async (t) => {
      const png = await render(page, scene);
      const found = scene.speckles === false ? [] : findSpeckles(png);
      assert.deepEqual(found.slice(0, 5), [], `${found.length} isolated black pixels (NaN?) at ${found.slice(0, 5).join(' ')}`);
      const reference = decodePng(fs.readFileSync(path.join(REPO_ROOT, 'tests/references', page, `${scene.name}.png`)));
      const mine = decodePng(png);
      const result = compareImages(reference, mine, OTHER_RENDERER_LIMITS);
      t.diagnostic(`${(100 * result.offShare).toFixed(3)}% off, mean ${result.meanDiff.toFixed(3)}, max ${result.maxDiff}`);
      // Every render is kept, to be looked at beside its reference.
      fs.mkdirSync(OUT, { recursive: true });
      fs.writeFileSync(path.join(OUT, `${page}-${scene.name}.firefox.png`), png);
      if (result.diffs && result.offShare > 0)
        fs.writeFileSync(path.join(OUT, `${page}-${scene.name}.diff.png`), encodePng(diffImage(reference, result.diffs)));
      assert.ok(result.pass, `${page} ${scene.name} in Firefox against the Chromium reference: ${result.reason}`);
    });
  }
}
