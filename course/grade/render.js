// Renders one scene of one page: a fresh browser context, the page at the scene's URL state,
// `await lab.ready`, then `lab.snapshot()` (js/lab.js, the test API). What the page reported in
// window.lab.errors (shader compile errors at their HTML line) comes back with the image.

const PNG_PREFIX = 'data:image/png;base64,';

/** `${base}/${page}?size=WxH&ui=0&lang=en&...params`; the scene's params win over nothing else. */
export function sceneUrl(base, page, size, params = {}) {
  const query = new URLSearchParams({ size, ui: '0', lang: 'en' });
  for (const [key, value] of Object.entries(params)) query.set(key, String(value));
  return `${base}/${page}?${query}`;
}

function parseSize(size) {
  const m = /^(\d+)x(\d+)$/.exec(size);
  if (!m) throw new Error(`course/grade/render.js: size must be WIDTHxHEIGHT, e.g. 256x256, got ${JSON.stringify(size)}`);
  return { width: Number(m[1]), height: Number(m[2]) };
}

/**
 * The work for the browser pool (a fresh page in the pool's context): renders `url` and resolves to
 * { png: Buffer | null, errors: string[], warnings: string[], failure: string | null }. Page failures (the page never
 * defines window.lab, say) are reported in `failure`, not thrown; only browser trouble throws.
 */
export function renderWork(url, size) {
  parseSize(size);
  return async ({ context }) => {
    const page = await context.newPage();
    try {
      const pageErrors = [];
      page.on('pageerror', (err) => pageErrors.push(`page error: ${err.message}`));
      page.on('response', (res) => {
        if (res.status() >= 400) pageErrors.push(`HTTP ${res.status()}: ${new URL(res.url()).pathname}`);
      });
      await page.goto(url, { waitUntil: 'load' });
      const defined = await page
        .waitForFunction(() => window.lab !== undefined, null, { timeout: 20_000 })
        .then(() => true, () => false);
      if (!defined) {
        return { png: null, errors: pageErrors, failure: `the page never started (window.lab undefined)${pageErrors.length ? `: ${pageErrors[0]}` : ''}` };
      }
      await page.evaluate(() => Promise.resolve(window.lab.ready).then(() => true, () => true));
      const errors = await page.evaluate(() => (window.lab.errors ?? []).map(String));
      // Lint warnings (a varying never written, an unused uniform), where js/lab.js offers them.
      const warnings = await page.evaluate(() => (Array.isArray(window.lab.warnings) ? window.lab.warnings.map(String) : []));
      const dataUrl = await page.evaluate(() => window.lab.snapshot());
      if (typeof dataUrl !== 'string' || !dataUrl.startsWith(PNG_PREFIX)) {
        return { png: null, errors, failure: 'lab.snapshot() did not return a PNG' };
      }
      return { png: Buffer.from(dataUrl.slice(PNG_PREFIX.length), 'base64'), errors: [...errors, ...pageErrors], warnings, failure: null };
    } finally {
      await page.close().catch(() => {});
    }
  };
}
