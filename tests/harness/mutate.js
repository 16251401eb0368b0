// A lesson page with one line changed, served in place of the real file at the same URL (its
// relative paths must resolve from the repo root) without writing anything to the repo. Used by
// the mutation checks: a test that passes on the solution must fail on a broken variant of it.
import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { REPO_ROOT } from '../../infra/browser.js';
import { openPage } from '../../infra/open-page.js';
import { withImports } from '../../infra/static-server.js';

/** The page's HTML with `line` (which must occur exactly once) replaced by `replacement`. */
export function mutatedHtml(pagePath, line, replacement) {
  const html = fs.readFileSync(path.join(REPO_ROOT, pagePath), 'utf8');
  assert.equal(html.split(line).length, 2, `expected "${line}" once in ${pagePath}; update this mutation`);
  return html.replace(line, replacement);
}

/**
 * Opens `pagePath` with `line` replaced, waits for lab.ready, and checks that the page compiled
 * and that the mutated shader (recognised by `marker`, a string in the replacement) is the one
 * running. Returns openPage's result.
 */
export async function openMutatedPage(lab, pagePath, params, { line, replacement, marker }) {
  // As the session's server would serve it (with its import-map entries: the research entry).
  const mutated = mutatedHtml(pagePath, line, replacement);
  const body = lab.imports ? withImports(mutated, lab.imports) : mutated;
  const opened = await openPage(lab, pagePath, params);
  const { page } = opened;
  // Request interception (pptr.dev, Page.setRequestInterception) answers this page's own URL with
  // the mutated body and lets every other request through; it is on for this page only.
  await page.setRequestInterception(true);
  page.on('request', (request) => {
    if (request.isInterceptResolutionHandled()) return;
    if (new URL(request.url()).pathname === `/${pagePath}`) request.respond({ status: 200, contentType: 'text/html; charset=utf-8', body });
    else request.continue();
  });
  await page.reload({ waitUntil: 'load' });
  await page.waitForFunction(() => window.lab !== undefined);
  await page.evaluate(() => window.lab.ready.then(() => true));
  assert.deepEqual(await opened.labErrors(), [], 'the mutated page compiles');
  const running = await page.evaluate(() => window.lab.material.vertexShader + window.lab.material.fragmentShader);
  assert.ok(running.includes(marker), 'the mutated page is the one running');
  return opened;
}
