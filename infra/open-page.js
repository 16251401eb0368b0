// Opens a lesson page in a fresh browser context and fails loudly on any error it reports,
// so a broken shader or a missing texture fails the test instead of rendering a black image.
const READY_TIMEOUT_MS = 60_000;
export const DEFAULT_PARAMS = { size: '512x512', ui: '0' };

function parseSize(size) {
  const match = /^(\d+)x(\d+)$/.exec(String(size));
  return match ? { width: Number(match[1]), height: Number(match[2]) } : { width: 512, height: 512 };
}

function formatErrors(list) {
  return list.map((e) => `  - ${e}`).join('\n');
}

// Rejects after ms, so a page whose lab.ready never settles fails with its errors instead of hanging.
function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what} did not happen within ${ms / 1000} s`)), ms);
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

/**
 * Opens `path` from the lab's server and waits for `await window.lab.ready`.
 * Throws if the page logged errors (page errors, console errors, failed or >= 400 requests,
 * window.lab.errors) unless `allowErrors` is set.
 * @returns {Promise<{ page, context, url: string, errors(): string[], labErrors(): Promise<string[]>, close(): Promise<void> }>}
 */
export async function openPage(lab, pagePath, params = {}, { allowErrors = false, timeout = READY_TIMEOUT_MS } = {}) {
  const url = pageUrl(lab.baseUrl, pagePath, params);
  const { width, height } = parseSize(params.size ?? DEFAULT_PARAMS.size);
  // Margin around the canvas so page layout never clips or scales it.
  const context = await lab.browser.newContext({
    viewport: { width: Math.max(1024, width + 64), height: Math.max(768, height + 64) },
    deviceScaleFactor: 1,
  });
  // Chromium asks for /favicon.ico on its own; the lessons have none, and that 404 is not a page error.
  await context.route('**/favicon.ico', (route) => route.fulfill({ status: 204, body: '' }));
  const page = await context.newPage();
  const collected = [];
  page.on('pageerror', (err) => collected.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => {
    if (msg.type() === 'error') {
      const where = msg.location()?.url;
      collected.push(`console.error: ${msg.text()}${where ? ` (${where})` : ''}`);
    }
  });
  page.on('requestfailed', (req) => collected.push(`request failed: ${req.url()} (${req.failure()?.errorText ?? 'unknown'})`));
  page.on('response', (res) => {
    if (res.status() >= 400) collected.push(`HTTP ${res.status()}: ${res.url()}`);
  });

  const close = () => context.close().catch(() => {});
  const labErrors = () =>
    page.evaluate(() => (Array.isArray(window.lab?.errors) ? window.lab.errors.map(String) : []));
  const fail = async (message, hint = '') => {
    await close();
    const errs = collected.length ? `\nerrors reported by the page:\n${formatErrors(collected)}` : '';
    throw new Error(`infra/open-page.js: ${url}: ${message}${errs}${hint}`);
  };

  // stage names what was being waited for, so a timeout says which step never finished.
  let stage = `load ${url}`;
  try {
    const started = Date.now();
    const left = () => Math.max(1, timeout - (Date.now() - started));
    await page.goto(url, { waitUntil: 'load', timeout });
    stage = 'window.lab to be defined (did the page script fail to load or throw?)';
    await page.waitForFunction(() => window.lab !== undefined, null, { timeout: left() });
    stage = 'await window.lab.ready';
    // ready may resolve to something unserializable (the renderer...), so only its settling is sent back.
    await withTimeout(page.evaluate(() => Promise.resolve(window.lab.ready).then(() => true)), left(), stage);
  } catch (err) {
    await fail(`while waiting for ${stage}: ${err.message.split('\n')[0]}`);
  }

  if (!allowErrors) {
    const fromLab = await labErrors();
    if (collected.length || fromLab.length) {
      const labPart = fromLab.length ? `\nwindow.lab.errors:\n${formatErrors(fromLab)}` : '';
      await fail(`the page reported errors${labPart}`, '\n(pass { allowErrors: true } to openPage if a test expects them)');
    }
  }

  return { page, context, url, errors: () => [...collected], labErrors, close };
}

/** PNG Buffer of the canvas as last drawn: window.lab.snapshot(), else a screenshot of the first canvas. */
export async function screenshot(page) {
  const hasSnapshot = await page.evaluate(() => typeof window.lab?.snapshot === 'function');
  if (!hasSnapshot) return page.locator('canvas').first().screenshot();
  const dataUrl = await page.evaluate(() => window.lab.snapshot());
  const prefix = 'data:image/png;base64,';
  if (typeof dataUrl !== 'string' || !dataUrl.startsWith(prefix)) {
    throw new Error(
      `infra/open-page.js: window.lab.snapshot() must resolve to a PNG data URL (${prefix}...), ` +
        `got ${typeof dataUrl === 'string' ? JSON.stringify(dataUrl.slice(0, 40)) : typeof dataUrl}`,
    );
  }
  return Buffer.from(dataUrl.slice(prefix.length), 'base64');
}
