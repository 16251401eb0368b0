// The Node half of opening a lesson page, for the tests and the grader: a fresh page (in a browser
// context the caller gives, or one shared per browser and viewport), the page's own trouble
// collected (page errors, console errors, failed or >= 400 requests), `plugins` named before the
// page's scripts run, every step under a time limit; the in-page half (wait for window.lab and
// its ready, collect errors, shader errors, warnings and a snapshot) is handin/capture.js's
// captureLab, the same function the hand-in page runs.
// openPage() is the tests' call: it fails loudly on any error, so a broken shader or a missing
// texture fails the test instead of rendering a black image.
import { captureLab, parseSize, PNG_PREFIX } from '../handin/capture.js';

export { parseSize };

const READY_TIMEOUT_MS = 60_000;
export const DEFAULT_PARAMS = { size: '512x512', ui: '0' };

/** Thrown when a step of opening or driving a page does not finish within its time limit. */
export class PageTimeout extends Error {
  constructor(what, ms) {
    super(`infra/open-page.js: ${what} did not finish within ${(ms / 1000).toFixed(1)} s`);
    this.name = 'PageTimeout';
  }
}

function formatErrors(list) {
  return list.map((e) => `  - ${e}`).join('\n');
}

// Rejects after ms, so a page whose lab.ready never settles (or a GPU process that hangs) fails
// with what it was doing instead of hanging the caller.
function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new PageTimeout(what, ms)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/** Builds `${baseUrl}/${path}?size=512x512&ui=0&...params`; params override the defaults. */
export function pageUrl(baseUrl, pagePath, params = {}) {
  const query = new URLSearchParams();
  for (const [key, value] of Object.entries({ ...DEFAULT_PARAMS, ...params })) {
    if (value !== undefined && value !== null) query.set(key, String(value));
  }
  return `${baseUrl}/${pagePath.replace(/^\/+/, '')}?${query}`;
}

/** A viewport with a margin around a `size` canvas, so page layout never clips or scales it. */
function viewportFor(size) {
  let canvas = parseSize(DEFAULT_PARAMS.size);
  try {
    canvas = parseSize(size ?? DEFAULT_PARAMS.size);
  } catch {
    // an odd size is the page's to report (a notice); the viewport keeps the default
  }
  return { width: Math.max(1024, canvas.width + 64), height: Math.max(768, canvas.height + 64) };
}

/**
 * A browser context for lesson pages of `size`: device pixel ratio 1, and /favicon.ico answered
 * (Chromium asks for it on its own; the lessons have none, and that 404 is not a page error).
 */
export async function newLabContext(browser, size) {
  const context = await browser.newContext({ viewport: viewportFor(size), deviceScaleFactor: 1 });
  await context.route('**/favicon.ico', (route) => route.fulfill({ status: 204, body: '' }));
  return context;
}

/**
 * openLabPage(browser, url, { size, plugins, timeout, consoleErrors, context }) opens `url` in a
 * context of its own (or in `context`, whose HTTP cache its pages then share) and resolves once
 * window.lab.ready has settled, with
 * { page, context, url, first (captureLab's result, no snapshot), errors(), capture(request, ms), close() }.
 * errors(): what the page reported outside window.lab (`consoleErrors: false` leaves out
 * console.error, where three.js also logs a shader's compile errors). capture(request) runs
 * captureLab in the page and adds `pageErrors`, the errors() since the previous capture.
 * A step over its time limit throws PageTimeout; nothing else about the page throws.
 */
export async function openLabPage(browser, url, { size, plugins = [], timeout = READY_TIMEOUT_MS, consoleErrors = true, context: shared = null } = {}) {
  const context = shared ?? await newLabContext(browser, size ?? new URL(url).searchParams.get('size') ?? undefined);
  let page = null;
  // Bounded: closing a page whose GPU process hangs may never finish (course/grade/browser-pool.js).
  const close = () => Promise.race([
    (shared ? page?.close() : context.close())?.catch(() => {}),
    new Promise((resolve) => setTimeout(resolve, 5000).unref()),
  ]);
  try {
    page = await context.newPage();
    // Plugins (js/plugins.js) are named before the page's scripts run, so their keys are read
    // from the URL like the page's own: the research room's variants (research/page/plugin.js).
    if (plugins.length) await page.addInitScript((list) => { window.labPlugins = list; }, plugins);
    const collected = [];
    page.on('pageerror', (err) => collected.push(`pageerror: ${err.message}`));
    page.on('console', (msg) => {
      if (consoleErrors && msg.type() === 'error') {
        const where = msg.location()?.url;
        collected.push(`console.error: ${msg.text()}${where ? ` (${where})` : ''}`);
      }
    });
    page.on('requestfailed', (req) => collected.push(`request failed: ${new URL(req.url()).pathname} (${req.failure()?.errorText ?? 'unknown'})`));
    page.on('response', (res) => {
      if (res.status() >= 400) collected.push(`HTTP ${res.status()}: ${new URL(res.url()).pathname}`);
    });
    let seen = 0;
    const capture = async (request = {}, ms = timeout) => {
      const result = await withTimeout(page.evaluate(captureLab, request), ms, `${url}: ${describe(request)}`);
      const pageErrors = collected.slice(seen);
      seen = collected.length;
      return { ...result, pageErrors };
    };
    const started = Date.now();
    await withTimeout(page.goto(url, { waitUntil: 'load', timeout: 0 }), timeout, `load ${url}`);
    const left = Math.max(1, timeout - (Date.now() - started));
    const first = await capture({ snapshot: false, waitMs: left }, left + 1000);
    return { page, context, url, first, errors: () => [...collected], capture, close };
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

// One browser context per browser and viewport, shared by the pages openPage opens: a page of
// its own (a fresh JavaScript realm and WebGL context) that finds three.js and the meshes in the
// context's cache. Measured on an idle 2-core machine: with Debian's full chromium, 3.5
// CPU-seconds an open instead of 4.3 in a context of its own; with the headless shell the tests
// run (tools/ensure-chromium.js), 1.5 either way. The lessons keep no storage, so nothing else
// carries from one page to the next.
const sharedContexts = new WeakMap(); // browser -> Map(viewport key -> Promise<BrowserContext>)

function sharedContext(browser, size) {
  if (!sharedContexts.has(browser)) sharedContexts.set(browser, new Map());
  const byViewport = sharedContexts.get(browser);
  const { width, height } = viewportFor(size);
  const key = `${width}x${height}`;
  if (!byViewport.has(key)) {
    const made = newLabContext(browser, size);
    made.catch(() => byViewport.delete(key));
    byViewport.set(key, made);
  }
  return byViewport.get(key);
}

/**
 * Opens `path` from the lab's server and waits for `await window.lab.ready`.
 * Throws if the page logged errors (page errors, console errors, failed or >= 400 requests,
 * window.lab.errors) unless `allowErrors` is set.
 * @returns {Promise<{ page, context, url: string, errors(): string[], labErrors(): Promise<string[]>, close(): Promise<void> }>}
 */
export async function openPage(lab, pagePath, params = {}, { allowErrors = false, timeout = READY_TIMEOUT_MS, plugins = lab.plugins ?? [] } = {}) {
  const url = pageUrl(lab.baseUrl, pagePath, params);
  let opened;
  try {
    const context = await sharedContext(lab.browser, params.size);
    opened = await openLabPage(lab.browser, url, { size: params.size, plugins, timeout, context });
  } catch (err) {
    throw new Error(`infra/open-page.js: ${url}: while waiting for the page: ${err.message.split('\n')[0]}`);
  }
  const { page, context, first, close } = opened;
  const fail = async (message, hint = '') => {
    await close();
    const collected = opened.errors();
    const errs = collected.length ? `\nerrors reported by the page:\n${formatErrors(collected)}` : '';
    throw new Error(`infra/open-page.js: ${url}: ${message}${errs}${hint}`);
  };
  if (!first.started) await fail('while waiting for window.lab to be defined (did the page script fail to load or throw?)');
  if (first.failure && !allowErrors) await fail(`while waiting for await window.lab.ready: ${first.failure}`);
  const labErrors = () => page.evaluate(() => (Array.isArray(window.lab?.errors) ? window.lab.errors.map(String) : []));
  if (!allowErrors && (opened.errors().length || first.errors.length)) {
    const labPart = first.errors.length ? `\nwindow.lab.errors:\n${formatErrors(first.errors)}` : '';
    await fail(`the page reported errors${labPart}`, '\n(pass { allowErrors: true } to openPage if a test expects them)');
  }
  return { page, context, url, errors: opened.errors, labErrors, capture: opened.capture, close };
}

/** PNG Buffer of the canvas as last drawn: window.lab.snapshot(), else a screenshot of the first canvas. */
export async function screenshot(page) {
  const hasSnapshot = await page.evaluate(() => typeof window.lab?.snapshot === 'function');
  if (!hasSnapshot) return page.locator('canvas').first().screenshot();
  const dataUrl = await page.evaluate(() => window.lab.snapshot());
  if (typeof dataUrl !== 'string' || !dataUrl.startsWith(PNG_PREFIX)) {
    throw new Error(
      `infra/open-page.js: window.lab.snapshot() must resolve to a PNG data URL (${PNG_PREFIX}...), ` +
        `got ${typeof dataUrl === 'string' ? JSON.stringify(dataUrl.slice(0, 40)) : typeof dataUrl}`,
    );
  }
  return Buffer.from(dataUrl.slice(PNG_PREFIX.length), 'base64');
}

/** The PNG bytes of captureLab's `png` data URL. */
export function pngBytes(dataUrl) {
  return Buffer.from(dataUrl.slice(PNG_PREFIX.length), 'base64');
}
