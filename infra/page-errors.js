// What a page reports outside window.lab, collected the same way in both engines (puppeteer's
// page events over the DevTools protocol and over WebDriver BiDi): uncaught errors, console
// errors, failed requests and responses >= 400. A test fails on any of them (openPage checks),
// so a missing texture fails it instead of rendering a black image.

// Browsers ask for /favicon.ico on their own (Firefox does; Chromium's headless shell does not);
// the lessons have none, and that 404 is not the page's. Ignored here rather than answered by
// request interception, which would disable the HTTP cache the pages of a browser share
// (pptr.dev, Page.setRequestInterception) and pause every request for a round trip to Node.
const ours = (url) => !new URL(url).pathname.endsWith('/favicon.ico');

/**
 * Starts collecting on `page`; returns the live list of messages ('pageerror: …',
 * 'console.error: … (url)', 'request failed: /path (reason)', 'HTTP 404: /path').
 * `consoleErrors: false` leaves out console.error, where three.js also logs a shader's compile
 * errors (the grader reads those from window.lab instead).
 */
export function collectPageErrors(page, { consoleErrors = true } = {}) {
  const collected = [];
  page.on('pageerror', (err) => collected.push(`pageerror: ${err?.message ?? err}`));
  page.on('console', (msg) => {
    if (!consoleErrors || msg.type() !== 'error') return;
    const where = msg.location()?.url;
    collected.push(`console.error: ${msg.text()}${where ? ` (${where})` : ''}`);
  });
  page.on('requestfailed', (req) => {
    if (ours(req.url())) collected.push(`request failed: ${new URL(req.url()).pathname} (${req.failure()?.errorText ?? 'unknown'})`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400 && ours(res.url())) collected.push(`HTTP ${res.status()}: ${new URL(res.url()).pathname}`);
  });
  return collected;
}
