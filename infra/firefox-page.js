// Opening a lesson page in the Firefox session (infra/firefox.js): the puppeteer counterpart of
// infra/open-page.js's openPage for Chromium, kept apart because the two drivers differ in
// where a page is sized (Firefox: the `size=` URL parameter only, no viewport emulation) and
// how a script runs before the page's own (puppeteer: page.evaluateOnNewDocument, a BiDi
// script.addPreloadScript; playwright: page.addInitScript).
import { pageUrl } from './open-page.js';

const READY_TIMEOUT_MS = 60_000;
export const PNG_PREFIX = 'data:image/png;base64,';

// In the page: waits for window.lab, then for lab.ready, and says how it settled. Runs in the
// page (page.evaluate sends only its source), so it refers to nothing outside its body.
// `atMs`: performance.now() when ready settled, i.e. milliseconds since the navigation started.
async function waitReady(waitMs) {
  const started = performance.now();
  while (!window.lab) {
    if (performance.now() - started > waitMs) return { started: false };
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
  const settled = await Promise.resolve(window.lab.ready).then(() => ({ ok: true }), (e) => ({ ok: false, reason: String(e?.message ?? e) }));
  return { started: true, atMs: performance.now(), ...settled, webgl: window.lab.webgl !== false, errors: Array.from(window.lab.errors ?? [], String) };
}

function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`infra/firefox-page.js: ${what} did not finish within ${ms / 1000} s`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/** What the page reports outside window.lab, as infra/open-page.js collects it for Chromium. */
function collectErrors(page) {
  const collected = [];
  page.on('pageerror', (err) => collected.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => {
    if (msg.type() === 'error') collected.push(`console.error: ${msg.text()}`);
  });
  // Firefox asks for /favicon.ico on its own; the lessons have none, and that 404 is not the page's.
  const ours = (url) => !new URL(url).pathname.endsWith('/favicon.ico');
  page.on('requestfailed', (req) => {
    if (ours(req.url())) collected.push(`request failed: ${new URL(req.url()).pathname} (${req.failure()?.errorText ?? 'unknown'})`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400 && ours(res.url())) collected.push(`HTTP ${res.status()}: ${new URL(res.url()).pathname}`);
  });
  return collected;
}

/**
 * Opens `pagePath` of the session's server with URL `params` (default size=512x512&ui=0, as
 * open-page.js), `plugins` set as window.labPlugins before the page's scripts run, and waits for
 * lab.ready. Throws, naming the URL and every error the page reported, when ready rejects or
 * anything was reported, unless `allowErrors`. Resolves
 * { page, url, ready: { ok, reason, atMs, webgl, errors }, loadMs, errors(),
 *   snapshot() -> PNG Buffer (lab.snapshot()), close() }.
 */
export async function openFirefoxPage(session, pagePath, params = {}, { plugins = session.plugins ?? [], allowErrors = false, timeout = READY_TIMEOUT_MS } = {}) {
  const url = pageUrl(session.baseUrl, pagePath, params);
  const { page, close } = await session.newPage();
  const collected = collectErrors(page);
  const fail = async (message) => {
    await close();
    const list = collected.length ? `\nerrors reported by the page:\n${collected.map((e) => `  - ${e}`).join('\n')}` : '';
    throw new Error(`infra/firefox-page.js: ${url}: ${message}${list}`);
  };
  let ready;
  const started = Date.now();
  try {
    if (plugins.length) await page.evaluateOnNewDocument((list) => { window.labPlugins = list; }, plugins);
    await withTimeout(page.goto(url, { waitUntil: 'load', timeout: 0 }), timeout, `load ${url}`);
    const left = Math.max(1, timeout - (Date.now() - started));
    ready = await withTimeout(page.evaluate(waitReady, left), left + 1000, 'await window.lab.ready');
  } catch (err) {
    await fail(err.message.split('\n')[0]);
  }
  const loadMs = Date.now() - started;
  if (!ready.started) await fail('window.lab never appeared (did the page script fail to load or throw?)');
  if (!allowErrors && !ready.ok) await fail(`lab.ready rejected: ${ready.reason}`);
  if (!allowErrors && (collected.length || ready.errors.length)) {
    const lab = ready.errors.length ? `\nwindow.lab.errors:\n${ready.errors.map((e) => `  - ${e}`).join('\n')}` : '';
    await fail(`the page reported errors${lab}\n(pass { allowErrors: true } if the test expects them)`);
  }
  return {
    page,
    url,
    ready,
    loadMs,
    errors: () => [...collected],
    async snapshot() {
      const dataUrl = await withTimeout(page.evaluate(() => window.lab.snapshot()), timeout, 'lab.snapshot()');
      if (typeof dataUrl !== 'string' || !dataUrl.startsWith(PNG_PREFIX)) {
        throw new Error(`infra/firefox-page.js: ${url}: lab.snapshot() must resolve to a PNG data URL, got ${typeof dataUrl === 'string' ? JSON.stringify(dataUrl.slice(0, 40)) : typeof dataUrl}`);
      }
      return Buffer.from(dataUrl.slice(PNG_PREFIX.length), 'base64');
    },
    close,
  };
}
