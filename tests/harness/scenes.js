// Table-driven screenshot tests: each scene is a page state (URL parameters) compared with its
// committed reference image, tests/references/<page>/<name>.png, and its record (<name>.json).
// Warm: one page per test file, opened once; each scene is lab.reset(params) (every key back to
// the page's defaults, then the scene's) and a snapshot, which costs a frame instead of a page
// load. The last test renders the scenes marked `coldCheck` both ways, warm (after every other
// scene, so state left over from any of them would show) and in a fresh page, and asserts
// byte-identical PNGs: the proof that warm stands for cold.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startLab } from '../../infra/browser.js';
import { openPage, screenshot, urlValues } from '../../infra/open-page.js';
import { expectMatchesReference, decodePng, exactDiffs } from './compare.js';
import { findSpeckles } from './speckles.js';
import { madeBy } from './made-by.js';

// Keys lab.reset leaves alone (README "Test API": start-only); a scene setting one needs its own page.
const START_ONLY = ['size', 'ui', 'lang'];

function checkScene(pagePath, { name, params = {}, fresh = false, coldCheck = false }) {
  const startOnly = START_ONLY.filter((k) => k in params);
  if (startOnly.length && !fresh) {
    throw new Error(`harness scenes: ${pagePath} scene "${name}" sets ${startOnly.join(', ')}, which lab.reset keeps; mark it fresh: true`);
  }
  if (![false, true, 'page', 'browser'].includes(fresh))
    throw new Error(`harness scenes: ${pagePath} scene "${name}": fresh is true, 'page' or 'browser', got ${JSON.stringify(fresh)}`);
  if (fresh && coldCheck)
    throw new Error(`harness scenes: ${pagePath} scene "${name}" is fresh, so it has no warm render to check; drop coldCheck`);
}

/** The checks every rendered scene passes: no NaN speckles, the reference under its rule. */
function checkRender(png, { page, pagePath, name, params = {}, speckles = true }, made) {
  const found = speckles ? findSpeckles(png) : [];
  assert.deepEqual(found.slice(0, 5), [], `${found.length} isolated black pixels (NaN?) at ${found.slice(0, 5).join(' ')}`);
  expectMatchesReference(png, `${page}/${name}`, { made, scene: { page: pagePath, params } });
}

/**
 * Declares one test per scene, then the warm = cold test. `scenes`: [{ name, params, section,
 * speckles = true, fresh = false, coldCheck = false }]: `section` names the handout section the
 * scene checks; `fresh: true` (or 'page') renders it in a page of its own (a scene about
 * load-time behaviour, or one setting a start-only key), `fresh: 'browser'` in a browser of its
 * own, for a picture that depends on what the GPU process drew before (the scene says why);
 * `coldCheck` puts it in the warm = cold test. Pages open at 512×512 with the panel hidden.
 * After each scene lab.errors and the page's own errors must be as before.
 */
export function describeScenes(pagePath, scenes) {
  const page = pagePath.replace(/\.html$/, '');
  for (const scene of scenes) checkScene(pagePath, scene);
  const checked = scenes.filter((s) => s.coldCheck);
  assert.ok(checked.length > 0, `harness scenes: mark at least one ${pagePath} scene coldCheck: true`);
  let lab;
  let made;
  let warm = null; // the shared page, or null after a failure (the next scene opens a new one)
  const warmShots = new Map();

  before(async () => {
    lab = await startLab();
  });
  after(async () => {
    await warm?.close();
    await lab?.close();
  });

  /** A page of its own, in the shared browser or (`browser`) in a browser of its own. */
  async function renderCold(params, { browser = false } = {}) {
    const session = browser ? await startLab() : lab;
    try {
      const opened = await openPage(session, pagePath, params);
      try {
        made ??= await madeBy(session, opened.page);
        return await screenshot(opened.page);
      } finally {
        await opened.close();
      }
    } finally {
      if (browser) await session.close();
    }
  }

  async function renderWarm(params) {
    if (!warm) {
      warm = await openPage(lab, pagePath, {});
      made ??= await madeBy(lab, warm.page);
    }
    const pageErrors = warm.errors().length;
    try {
      // As URL strings, so lab.reset parses them as a fresh page parses its address: typed
      // values take another path (lab.set keeps wireframe: 1 as the number 1, and three.js
      // draws a wireframe only for `material.wireframe === true`).
      const { took, errors } = await warm.page.evaluate(async (p) => {
        const took = await window.lab.reset(p);
        return { took, errors: window.lab.errors.map(String) };
      }, urlValues(params));
      const refused = Object.keys(took).filter((k) => !took[k]);
      assert.deepEqual(refused, [], `lab.reset(${JSON.stringify(params)}) refused ${refused.join(', ')}`);
      assert.deepEqual(errors, [], 'lab.errors gained errors in this scene');
      assert.deepEqual(warm.errors().slice(pageErrors), [], 'the page reported errors in this scene');
      return await screenshot(warm.page);
    } catch (err) {
      // A page left in an unknown state must not decide the next scene.
      await warm.close();
      warm = null;
      throw err;
    }
  }

  for (const scene of scenes) {
    const { name, params = {}, section = '', fresh = false } = scene;
    test(`${page}: ${name}${section ? ` (${section})` : ''}${fresh ? ` [fresh ${fresh === 'browser' ? 'browser' : 'page'}]` : ''}`, async () => {
      const png = fresh ? await renderCold(params, { browser: fresh === 'browser' }) : await renderWarm(params);
      if (!fresh) warmShots.set(name, png);
      checkRender(png, { ...scene, page, pagePath }, made);
    });
  }

  test(`${page}: warm = cold, byte-identical PNGs for ${checked.map((s) => s.name).join(', ')}`, async () => {
    for (const { name, params = {} } of checked) {
      const cold = await renderCold(params);
      // Rendered again warm after every other scene, and in its place in the table.
      const shots = [['after all scenes', await renderWarm(params)]];
      if (warmShots.has(name)) shots.push(['in table order', warmShots.get(name)]);
      for (const [when, png] of shots) {
        if (png.equals(cold)) continue;
        const { differing, maxDiff } = exactDiffs(decodePng(png), decodePng(cold));
        assert.fail(
          `${page} ${name}: warm (${when}) and cold renders differ: ${differing} pixels, by up to ${maxDiff}/255 (PNG bytes differ too)`,
        );
      }
    }
  });
}
