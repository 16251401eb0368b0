// Table-driven screenshot tests: each scene is a page state (URL parameters) compared with its
// committed reference image, tests/references/<page>/<name>.png.
import { test, before, after } from 'node:test';
import { startLab } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { expectMatchesReference } from './compare.js';
import { findSpeckles } from './speckles.js';
import assert from 'node:assert/strict';

/**
 * Declares one test per scene. `scenes`: [{ name, params, section }] where `section` names the
 * handout section the scene checks; the page opens at 512×512 with the panel hidden. Every
 * scene is also checked for NaN speckles (isolated black pixels) unless it says `speckles: false`.
 */
export function describeScenes(pagePath, scenes) {
  let lab;
  before(async () => {
    lab = await startLab();
  });
  after(async () => lab?.close());
  const page = pagePath.replace(/\.html$/, '');
  for (const { name, params = {}, section = '', speckles: checkSpeckles = true } of scenes) {
    test(`${page}: ${name}${section ? ` (${section})` : ''}`, async () => {
      const opened = await openPage(lab, pagePath, params);
      try {
        const png = await screenshot(opened.page);
        const speckles = checkSpeckles ? findSpeckles(png) : [];
        assert.deepEqual(speckles.slice(0, 5), [], `${speckles.length} isolated black pixels (NaN?) at ${speckles.slice(0, 5).join(' ')}`);
        expectMatchesReference(png, `${page}/${name}`);
      } finally {
        await opened.close();
      }
    });
  }
}
