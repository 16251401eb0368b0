// The browsers of a grading run: one headless Chromium per render worker, launched on first use
// and replaced after a render that timed out, lost its WebGL context or crashed.
//
// Why a browser per worker, and why replace it: with SwiftShader every WebGL context of a browser
// shares one GPU process, and a draw call that never ends (an endless loop in a shader) blocks
// that process. Closing the page does not free it; every other render in that browser then hangs
// too (measured: even page.goto of a fresh context times out). Closing the browser kills the GPU
// process. With one browser per worker, a student's endless loop stalls only the worker grading
// it, and a timeout never depends on what another worker was rendering at the time.
import { launchBrowser, closeBrowser } from '../../infra/browser.js';

/**
 * createBrowserSlot({ launch }) -> { browser(), restart(), generation, restarts, close() }.
 * browser() resolves to the slot's running browser (launching one if needed); restart() closes
 * it (a hung GPU process dies with it) so the next browser() launches a fresh one; `generation`
 * counts the browsers, so a worker knows its pages belong to a dead one.
 */
export function createBrowserSlot({ launch = () => launchBrowser() } = {}) {
  let current = null;
  let generation = 0;
  let restarts = 0;

  // Forgets the running browser and closes it (bounded, then killed: a hung one may never say it closed).
  async function shut() {
    const old = current;
    current = null;
    const browser = await old?.catch(() => null);
    if (browser) await closeBrowser(browser);
  }

  return {
    async browser() {
      if (!current) {
        generation++;
        const launching = Promise.resolve().then(launch);
        current = launching;
        launching.catch(() => {
          if (current === launching) current = null; // a failed launch is retried by the next call
        });
      }
      const browser = await current;
      if (!browser.connected) {
        // The browser died on its own (killed, crashed): launch another.
        current = null;
        return this.browser();
      }
      return browser;
    },
    async restart() {
      restarts++;
      await shut();
    },
    get generation() {
      return generation;
    },
    get restarts() {
      return restarts;
    },
    close: shut,
  };
}
