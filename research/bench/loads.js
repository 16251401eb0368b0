// Page load -> lab.ready, and frames drawn while idle ("must be 0: render on
// demand"), for each lesson page as a student opens it (no parameters, panel shown), each load
// in a browser context of its own, so nothing comes from the cache: a student's first open.
import { setTimeout as sleep } from 'node:timers/promises';

const PAGES = ['simpleTexture', 'phong', 'envMapping', 'normalMapping'];
const RUNS = 5;
const IDLE_MS = 2000;

// Before the page's scripts: note when lab.ready settles, in ms since navigation start
// (performance.now()'s origin), so the figure does not include the test's round trips.
const HOOK = `(() => {
  const poll = setInterval(() => {
    if (!window.lab) return;
    clearInterval(poll);
    Promise.resolve(window.lab.ready).finally(() => { window.__benchReadyAt = performance.now(); });
  }, 1);
})();`;

async function loadOnce(lab, page) {
  const context = await lab.browser.createBrowserContext();
  try {
    const tab = await context.newPage();
    await tab.evaluateOnNewDocument(HOOK);
    await tab.goto(`${lab.baseUrl}/${page}.html`, { waitUntil: 'load' });
    await tab.waitForFunction(() => window.__benchReadyAt !== undefined, { timeout: 60000 });
    const readyAt = await tab.evaluate(() => window.__benchReadyAt);
    const before = await tab.evaluate(() => window.lab.frames);
    await sleep(IDLE_MS);
    const after = await tab.evaluate(() => window.lab.frames);
    const errors = await tab.evaluate(() => window.lab.errors.length);
    if (errors) throw new Error(`bench/loads: ${page}.html reported ${errors} error(s) while loading`);
    return { readyAt, idleFrames: after - before };
  } finally {
    await context.close();
  }
}

/** [{ page, median, min, max, idleFrames }] over RUNS fresh loads of each page. */
export async function measureLoads(lab) {
  const out = [];
  for (const page of PAGES) {
    const runs = [];
    for (let i = 0; i < RUNS; i++) runs.push(await loadOnce(lab, page));
    const times = runs.map((r) => r.readyAt).sort((a, b) => a - b);
    out.push({
      page,
      median: times[Math.floor(times.length / 2)],
      min: times[0],
      max: times[times.length - 1],
      idleFrames: Math.max(...runs.map((r) => r.idleFrames)),
    });
  }
  return out;
}
