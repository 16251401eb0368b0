// One way to open a lesson page in either engine, for the checks that run in both (tests/lessons/):
// Chromium through infra/browser.js and infra/open-page.js (playwright), Firefox through
// infra/firefox.js (puppeteer over WebDriver BiDi). Both drivers' pages answer evaluate(fn, arg),
// which is all these checks ask of a page besides its picture.
import { startLab } from './browser.js';
import { openPage, screenshot } from './open-page.js';
import { startFirefoxLab, openFirefoxPage } from './firefox.js';

/** A session of `engine` ('chromium' | 'firefox') on the repository's pages; options as startLab's. */
export function startEngine(engine, options = {}) {
  if (engine === 'chromium') return startLab(options);
  if (engine === 'firefox') return startFirefoxLab(options);
  throw new Error(`infra/engine-session.js: unknown engine "${engine}" (known: chromium, firefox)`);
}

/**
 * Opens `pagePath` with URL `params` in a session of startEngine and waits for lab.ready, as
 * openPage does. Resolves { page, errors(), snapshot() -> PNG Buffer, reset(params), close() }:
 * reset(params) is lab.reset with the values as the URL would carry them (every key back to the
 * page's default, then these), so one page stands for a page opened at that address.
 */
export async function openEnginePage(session, pagePath, params = {}, options = {}) {
  const opened = session.engine === 'firefox'
    ? await openFirefoxPage(session, pagePath, params, options)
    : await openPage(session, pagePath, params, options).then((o) => ({ ...o, snapshot: () => screenshot(o.page) }));
  const reset = (next) => opened.page.evaluate((p) => window.lab.reset(p), Object.fromEntries(Object.entries(next).map(([k, v]) => [k, String(v)])));
  return { ...opened, reset };
}
