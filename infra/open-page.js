// The Node half of opening a lesson page, for the tests, the grader and the benchmarks, in either
// engine (a session of startLab): a fresh page in the context its browser's pages share, the
// page's own trouble collected, every step under a time limit; the in-page half (wait for
// window.lab and its ready, collect errors, shader errors, warnings and a snapshot) is
// captureLab, the same function the hand-in page runs.
// openPage() is the tests' call: it fails loudly on any error, so a broken shader or a missing
// texture fails the test instead of rendering a black image.
import { captureLab, PNG_PREFIX } from '../lesson/capture.js';
import { lessonUrl } from '../lesson/url.js';
import { collectPageErrors } from './page-errors.js';
import { withTimeout, settleWithin } from './timeout.js';

const READY_TIMEOUT_MS = 60_000;
const CLOSE_LIMIT_MS = 5000;
export const DEFAULT_PARAMS = { size: '512x512', ui: '0' };

function formatErrors(list) {
  return list.map((e) => `  - ${e}`).join('\n');
}

/** `${baseUrl}/${path}?size=512x512&ui=0&...params`: the tools' defaults, which params override. */
export function pageUrl(baseUrl, pagePath, params = {}) {
  return lessonUrl(baseUrl, pagePath, { ...DEFAULT_PARAMS, ...params });
}

// One browser context per browser, shared by the pages opened in it: each page is a fresh
// JavaScript realm and WebGL context that finds three.js and the meshes in the context's HTTP
// cache. The lessons keep no storage, so nothing else carries from one page to the next. Pages
// are sized by `size=` alone (device pixel ratio 1, README "Test API"): Firefox has no viewport
// emulation over WebDriver BiDi, and Chromium's window is launched large enough.
const sharedContexts = new WeakMap(); // browser -> Promise<BrowserContext>

/** The context the pages of `browser` share (made on first use). */
export function labContext(browser) {
  if (!sharedContexts.has(browser)) {
    const made = browser.createBrowserContext();
    made.catch(() => sharedContexts.delete(browser));
    sharedContexts.set(browser, made);
  }
  return sharedContexts.get(browser);
}

/**
 * openLabPage(browser, url, { timeout, consoleErrors, context }) opens `url` in a new
 * page of `context` (default: labContext(browser)) and resolves once window.lab.ready has
 * settled, with { page, context, url, first (captureLab's result, no snapshot), loadMs, errors(),
 * capture(request, ms), close() }. errors(): what the page reported outside window.lab
 * (collectPageErrors). capture(request) runs captureLab in the page and adds `pageErrors`,
 * the errors() since the previous capture. A step over its time limit throws PageTimeout;
 * nothing else about the page throws.
 */
export async function openLabPage(browser, url, { timeout = READY_TIMEOUT_MS, consoleErrors = true, context = null } = {}) {
  let page = null;
  // Bounded: closing a page whose GPU process hangs may never finish (the grader's browser pool).
  const close = () => settleWithin(page?.close(), CLOSE_LIMIT_MS);
  try {
    const started = Date.now();
    page = await (context ?? (await labContext(browser))).newPage();
    const collected = collectPageErrors(page, { consoleErrors });
    let seen = 0;
    const capture = async (request = {}, ms = timeout) => {
      const result = await withTimeout(page.evaluate(captureLab, request), ms, `open-page: ${url}: ${describe(request)}`);
      const pageErrors = collected.slice(seen);
      seen = collected.length;
      return { ...result, pageErrors };
    };
    await withTimeout(page.goto(url, { waitUntil: 'load', timeout: 0 }), timeout, `open-page: load ${url}`);
    const left = Math.max(1, timeout - (Date.now() - started));
    const first = await capture({ snapshot: false, waitMs: left }, left + 1000);
    return { page, context: page.browserContext(), url, first, loadMs: Date.now() - started, errors: () => [...collected], capture, close };
  } catch (err) {
    await close();
    throw err;
  }
}

function describe(request) {
  if (request.shaders) return 'lab.setShaders';
  if (request.params) return `lab.reset(${JSON.stringify(request.params)})`;
  return 'await window.lab.ready';
}

/** Scene params as the URL carries them (pageUrl writes String(value)), for lab.reset. */
export function urlValues(params) {
  return Object.fromEntries(Object.entries(params).map(([key, value]) => [key, String(value)]));
}

/**
 * Opens `path` from the lab's server (a session of startLab, either engine)
 * and waits for `await window.lab.ready`. Throws if the page logged errors (page errors, console
 * errors, failed or >= 400 requests, window.lab.errors) unless `allowErrors` is set.
 * @returns {Promise<{ page, context, url: string, loadMs, errors(): string[], labErrors(): Promise<string[]>,
 *   capture(request, ms), snapshot(): Promise<Buffer>, reset(params): Promise, close(): Promise<void> }>}
 * reset(params) is lab.reset with the values as the URL would carry them (every key back to the
 * page's default, then these), so one page stands for a page opened at that address.
 * goto(path, params) loads another address in the same tab (a new document, checked as a page
 * opened there is), quicker than a new page (bench RESULTS, "Reloading a tab"), for what
 * lab.reset cannot set (start-only keys: size, ui, lang).
 */
export async function openPage(lab, pagePath, params = {}, { allowErrors = false, timeout = READY_TIMEOUT_MS } = {}) {
  const url = pageUrl(lab.baseUrl, pagePath, params);
  let opened;
  try {
    opened = await openLabPage(lab.browser, url, { timeout });
  } catch (err) {
    throw new Error(`open-page: ${url}: while waiting for the page: ${err.message.split('\n')[0]}`, { cause: err });
  }
  const { page, context, first, close } = opened;
  const fail = async (message, hint = '') => {
    await close();
    const collected = opened.errors();
    const errs = collected.length ? `\nerrors reported by the page:\n${formatErrors(collected)}` : '';
    throw new Error(`open-page: ${url}: ${message}${errs}${hint}`);
  };
  if (!first.started) await fail('while waiting for window.lab to be defined (did the page script fail to load or throw?)');
  if (first.failure && !allowErrors) await fail(`while waiting for await window.lab.ready: ${first.failure}`);
  const labErrors = () => page.evaluate(() => (Array.isArray(window.lab?.errors) ? window.lab.errors.map(String) : []));
  if (!allowErrors && (opened.errors().length || first.errors.length)) {
    const labPart = first.errors.length ? `\nwindow.lab.errors:\n${formatErrors(first.errors)}` : '';
    await fail(`the page reported errors${labPart}`, '\n(pass { allowErrors: true } to openPage if a test expects them)');
  }
  return {
    page,
    context,
    url,
    loadMs: opened.loadMs,
    errors: opened.errors,
    labErrors,
    capture: opened.capture,
    close,
    snapshot: () => withTimeout(screenshot(page), timeout, `open-page: ${url}: lab.snapshot()`),
    reset: (next) => page.evaluate((p) => window.lab.reset(p), urlValues(next)),
    async goto(nextPath, nextParams = {}) {
      const next = pageUrl(lab.baseUrl, nextPath, nextParams);
      const started = Date.now();
      await withTimeout(page.goto(next, { waitUntil: 'load', timeout: 0 }), timeout, `open-page: load ${next}`);
      const left = Math.max(1, timeout - (Date.now() - started));
      const loaded = await opened.capture({ snapshot: false, waitMs: left }, left + 1000);
      const trouble = !loaded.started
        ? 'window.lab was never defined (did the page script fail to load or throw?)'
        : allowErrors
          ? null
          : (loaded.failure ?? (loaded.errors.length || loaded.pageErrors.length ? 'the page reported errors' : null));
      if (trouble) {
        const errs = [...loaded.errors, ...loaded.pageErrors];
        throw new Error(`open-page: ${next}: ${trouble}${errs.length ? `:\n${formatErrors(errs)}` : ''}`);
      }
    },
  };
}

/** PNG Buffer of the canvas as last drawn: window.lab.snapshot(), else a screenshot of the first canvas. */
export async function screenshot(page) {
  const hasSnapshot = await page.evaluate(() => typeof window.lab?.snapshot === 'function');
  if (!hasSnapshot) return Buffer.from(await (await page.$('canvas')).screenshot());
  const dataUrl = await page.evaluate(() => window.lab.snapshot());
  if (typeof dataUrl !== 'string' || !dataUrl.startsWith(PNG_PREFIX)) {
    throw new Error(
      `open-page: window.lab.snapshot() must resolve to a PNG data URL (${PNG_PREFIX}...), ` +
        `got ${typeof dataUrl === 'string' ? JSON.stringify(dataUrl.slice(0, 40)) : typeof dataUrl}`,
    );
  }
  return pngBytes(dataUrl);
}

/** The PNG bytes of captureLab's `png` data URL. */
export function pngBytes(dataUrl) {
  return Buffer.from(dataUrl.slice(PNG_PREFIX.length), 'base64');
}
