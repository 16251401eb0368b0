// Browser side of the tools and tests: one headless system Chromium (or Firefox, infra/firefox.js)
// and one static server per test file, both driven by puppeteer-core (Chromium over the DevTools
// protocol, Firefox over WebDriver BiDi). Launching takes seconds, so test files call startLab()
// in before() and lab.close() in after().
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';
import { findChromium, chromiumCandidate } from './chromium.js';
import { launchFirefox } from './firefox.js';
import { startServer } from './static-server.js';
import { settleWithin } from './timeout.js';
import { reapWithProcess } from './reaper.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

// SwiftShader (software WebGL) instead of a GPU: every machine, CI included, renders the same
// bytes, which is what lets the reference images be compared with tight thresholds.
// The network/update flags stop Chromium from calling home, which would fail and slow startup here.
// ANGLE's Vulkan back end builds every program from graphics pipeline libraries when the driver
// offers them (ANGLE's vk_features.h, supportsGraphicsPipelineLibrary); on SwiftShader that costs
// about three times a monolithic pipeline's compile for the same pixels, byte for byte, and the
// pipeline warmed up at link time is one the first draw does not use (bench RESULTS, "Monolithic
// pipelines").
// The window holds the largest page the tools open (a 1024×1024 canvas and its margin) and the
// hand-in page: pages are sized by their `size=` parameter, never by viewport emulation, which
// Firefox does not have (infra/open-page.js).
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--enable-unsafe-swiftshader',
  '--disable-angle-features=supportsGraphicsPipelineLibrary,warmUpPipelineCacheAtLink',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--window-size=1280,1088',
];

const LAUNCH_TIMEOUT_MS = 60_000;
const CLOSE_LIMIT_MS = 10_000;

/**
 * Launches headless Chromium (infra/chromium.js findChromium: CHROMIUM_PATH, else Debian's
 * headless shell, else /usr/bin/chromium). `headless: 'shell'` is puppeteer's mode for the
 * headless shell (pptr.dev, "Headless mode"): the old headless, which the shell only has.
 * The DevTools protocol goes over a pipe (`pipe: true`, Chromium's --remote-debugging-pipe), which
 * the kernel closes when Node dies however it dies, and Chromium exits when it closes; the
 * reaper kills the rest of its process group then. Signals are left to the
 * program: puppeteer's own handlers would close the browser on SIGTERM and carry on without it.
 * @returns {Promise<import('puppeteer-core').Browser>}
 */
export async function launchBrowser({ executablePath = findChromium(), args = CHROMIUM_ARGS } = {}) {
  if (!executablePath) {
    throw new Error(
      `browser: Chromium not found at ${chromiumCandidate()}; ` +
        'run `node tools/ensure-chromium.js` (npm test does this first), ' +
        '`sudo apt-get install chromium-headless-shell`, or set CHROMIUM_PATH',
    );
  }
  try {
    // defaultViewport null: no Emulation.setDeviceMetricsOverride per page; the window is the viewport.
    const browser = await puppeteer.launch({
      executablePath,
      args,
      headless: 'shell',
      defaultViewport: null,
      timeout: LAUNCH_TIMEOUT_MS,
      pipe: true,
      handleSIGINT: false,
      handleSIGTERM: false,
      handleSIGHUP: false,
    });
    reapWithProcess(browser.process());
    return browser;
  } catch (err) {
    throw new Error(
      `browser: could not launch ${executablePath}: ${err.message.split('\n')[0]}\n` +
        `Check that \`${executablePath} --headless --no-sandbox --version\` works; reinstall it with apt-get (chromium-headless-shell or chromium).`,
      { cause: err },
    );
  }
}

/**
 * Closes `browser` within a time limit, then kills what is left of it: a GPU process hung on a
 * student's endless loop may never let it answer, and outlives the browser process on its own.
 * puppeteer starts Chromium as the leader of a process group of its own (detached, as
 * @puppeteer/browsers launch() does on Linux), so the group's id is the browser's pid.
 */
export async function closeBrowser(browser) {
  await settleWithin(browser.close(), CLOSE_LIMIT_MS);
  const pid = browser.process()?.pid;
  if (!pid) return;
  try {
    process.kill(-pid, 'SIGKILL');
  } catch {
    // ESRCH: the whole group has exited already
  }
}

// puppeteer's browser.version() is 'HeadlessChrome/156.0.…' or 'firefox/140.…' (the product
// before the slash); the references record '<engine> <version>' (tests/harness/made-by.js).
const versionOf = async (browser) => (await browser.version()).split('/').pop();

/**
 * Starts the static server on `root` (default: repo root) at a free port and launches
 * `engine` ('chromium' | 'firefox'; the rest of the options are launchBrowser's or
 * launchFirefox's), or serves `root` to the `browser` of another session (its close() then
 * leaves that browser open): a second root for the same file costs a server, not a launch.
 * `imports`: import-map entries the server adds to every page (research/entry.js's, say).
 * @returns {Promise<{ server, browser, baseUrl, engine, version, display, imports, launchMs, close(): Promise<void> }>}
 */
export async function startLab({ engine = 'chromium', root = REPO_ROOT, imports = null, browser: shared = null, ...launchOptions } = {}) {
  if (engine !== 'chromium' && engine !== 'firefox') throw new Error(`browser: unknown engine "${engine}" (known: chromium, firefox)`);
  const server = await startServer({ root, port: 0, imports });
  const started = Date.now();
  let browser = shared;
  let firefox = null;
  let version;
  try {
    if (engine === 'firefox' && !shared) {
      firefox = await launchFirefox(launchOptions);
      browser = firefox.browser;
    }
    browser ??= await launchBrowser(launchOptions);
    version = await versionOf(browser);
  } catch (err) {
    if (!shared && browser) await (firefox ? firefox.close() : closeBrowser(browser));
    await server.close();
    throw err;
  }
  let closing;
  return {
    server,
    browser,
    baseUrl: server.url,
    engine,
    version,
    display: firefox?.display ?? null,
    imports,
    launchMs: Date.now() - started,
    // Idempotent, so an after() hook and a failing test can both call it.
    close() {
      closing ??= (async () => {
        if (firefox) await firefox.close();
        else if (!shared) await closeBrowser(browser);
        await server.close();
      })();
      return closing;
    },
  };
}
