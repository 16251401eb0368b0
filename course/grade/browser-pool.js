// One headless Chromium shared by all the renders of a grading run, with a time limit per
// render that survives a shader which loops forever.
//
// Why it is more than a timer: with SwiftShader every WebGL context of the browser shares one GPU
// process, and a draw call that never ends blocks that process. Closing the page does not free
// it; every other render in the browser then hangs too (measured: even page.goto of a fresh
// context times out). So on a timeout the browser is closed (which kills the GPU process) and a
// new one launched, and renders that were running beside the culprit get a second chance alone:
// only a render that also times out with the browser to itself is really "timed out".
import { launchBrowser } from '../../infra/browser.js';

const CLOSE_LIMIT_MS = 15_000;

/** Thrown by run() when the work timed out with the browser to itself. */
export class RenderTimeout extends Error {
  constructor(ms) {
    super(`timed out after ${(ms / 1000).toFixed(0)} s (a shader that never finishes, e.g. an endless loop)`);
    this.name = 'RenderTimeout';
  }
}

function limit(promise, ms) {
  let timer;
  const expired = new Promise((resolve) => {
    timer = setTimeout(() => resolve({ status: 'timeout' }), ms);
  });
  return Promise.race([promise, expired]).finally(() => clearTimeout(timer));
}

// Renders share one context per browser, so js/, data/ and three.js come from its HTTP cache
// (the grade server lets them be cached) and each render still gets a fresh page.
async function start(launch) {
  const browser = await launch();
  const context = await browser.newContext({ viewport: { width: 800, height: 800 }, deviceScaleFactor: 1 });
  await context.route('**/favicon.ico', (route) => route.fulfill({ status: 204, body: '' }));
  return { browser, context };
}

/**
 * createBrowserPool({ timeoutMs, launch }) -> { run(work), restarts, close() }.
 * `work({ browser, context })` does one render in a page of its own and resolves to its
 * result; it must close that page.
 */
export function createBrowserPool({ timeoutMs = 30_000, launch = () => launchBrowser() } = {}) {
  let generation = 0;
  let current = start(launch);
  let restarts = 0;
  // A readers-writer lock: renders share the browser, a retry has it alone.
  let readers = 0;
  let writer = false;
  let writersWaiting = 0;
  let waiters = [];
  const wake = () => {
    const list = waiters;
    waiters = [];
    list.forEach((resolve) => resolve());
  };
  const wait = () => new Promise((resolve) => waiters.push(resolve));
  const active = new Set();

  async function shared(fn) {
    while (writer || writersWaiting > 0) await wait();
    readers++;
    try {
      return await fn();
    } finally {
      readers--;
      wake();
    }
  }

  async function exclusive(fn) {
    writersWaiting++;
    while (writer || readers > 0) await wait();
    writersWaiting--;
    writer = true;
    try {
      return await fn();
    } finally {
      writer = false;
      wake();
    }
  }

  // Single flight per generation: the first timeout of a generation restarts, later ones join.
  function restart(fromGeneration) {
    if (fromGeneration !== generation) return current;
    generation++;
    restarts++;
    const old = current;
    current = (async () => {
      const running = await old.catch(() => null);
      if (running) await limit(running.browser.close().catch(() => {}), CLOSE_LIMIT_MS);
      return start(launch);
    })();
    return current;
  }

  async function attempt(work) {
    const gen = generation;
    const running = await current;
    const record = { alone: true };
    if (active.size) {
      record.alone = false;
      for (const other of active) other.alone = false;
    }
    active.add(record);
    try {
      const outcome = await limit(
        Promise.resolve().then(() => work(running)).then((value) => ({ status: 'ok', value }), (error) => ({ status: 'error', error })),
        timeoutMs,
      );
      if (outcome.status === 'timeout') {
        await restart(gen);
        return { ...outcome, alone: record.alone };
      }
      // An error while the browser was being replaced is the restart's doing, not the work's.
      if (outcome.status === 'error' && gen !== generation) return { status: 'restarted' };
      if (outcome.status === 'error' && !running.browser.isConnected()) {
        await restart(gen);
        return { status: 'restarted' };
      }
      return outcome;
    } finally {
      active.delete(record);
    }
  }

  return {
    /** Runs work(browser) under the time limit; throws RenderTimeout or the work's own error. */
    async run(work) {
      const first = await shared(() => attempt(work));
      if (first.status === 'ok') return first.value;
      if (first.status === 'timeout' && first.alone) throw new RenderTimeout(timeoutMs);
      const second = await exclusive(() => attempt(work));
      if (second.status === 'ok') return second.value;
      if (second.status === 'timeout') throw new RenderTimeout(timeoutMs);
      throw second.error ?? new Error('course/grade/browser-pool.js: the browser restarted twice during one render');
    },
    get restarts() {
      return restarts;
    },
    async close() {
      const running = await current.catch(() => null);
      if (running) await limit(running.browser.close().catch(() => {}), CLOSE_LIMIT_MS);
    },
  };
}
