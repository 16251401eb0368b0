// Browser side of the test harness: one headless system Chromium and one static server per test file.
// Launching takes seconds, so test files call startLab() in before() and lab.close() in after().
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { findChromium, chromiumCandidate } from '../tools/ensure-chromium.js';
import { startServer } from './static-server.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

// playwright-core is CommonJS; require() loads it in 0.79 CPU-seconds, the ESM `import` in 1.03
// (measured, 8 runs each): every test file and grading process that opens a page pays it once.
const { chromium } = createRequire(import.meta.url)('playwright-core');

// SwiftShader (software WebGL) instead of a GPU: every machine, CI included, renders the same
// bytes, which is what lets the reference images be compared with tight thresholds.
// The network/update flags stop Chromium from calling home, which would fail and slow startup here.
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];

const LAUNCH_TIMEOUT_MS = 60_000;

/** Launches headless Chromium (tools/ensure-chromium.js findChromium: CHROMIUM_PATH, else Debian's headless shell, else /usr/bin/chromium). @returns {Promise<import('playwright-core').Browser>} */
export async function launchBrowser({ executablePath = findChromium(), args = CHROMIUM_ARGS } = {}) {
  if (!executablePath) {
    throw new Error(
      `infra/browser.js: Chromium not found at ${chromiumCandidate()}; ` +
        'run `node tools/ensure-chromium.js` (npm test does this first), ' +
        '`sudo apt-get install chromium-headless-shell`, or set CHROMIUM_PATH',
    );
  }
  try {
    return await chromium.launch({ executablePath, args, timeout: LAUNCH_TIMEOUT_MS });
  } catch (err) {
    throw new Error(
      `infra/browser.js: could not launch ${executablePath}: ${err.message}\n` +
        `Check that \`${executablePath} --headless --no-sandbox --version\` works; reinstall it with apt-get (chromium-headless-shell or chromium).`,
    );
  }
}

/**
 * Starts the static server on `root` (default: repo root) at a free port and launches Chromium,
 * or serves `root` to the `browser` of another session (its close() then leaves that browser
 * open): a second root for the same file costs a server, not a launch.
 * @returns {Promise<{ server, browser, baseUrl: string, close(): Promise<void> }>}
 */
export async function startLab({ root = REPO_ROOT, plugins = [], browser: shared = null, ...launchOptions } = {}) {
  const server = await startServer({ root, port: 0 });
  let browser = shared;
  try {
    browser ??= await launchBrowser(launchOptions);
  } catch (err) {
    await server.close();
    throw err;
  }
  let closing;
  return {
    server,
    browser,
    baseUrl: server.url,
    // Plugins every page opened through this session loads (infra/open-page.js).
    plugins,
    // Idempotent, so an after() hook and a failing test can both call it.
    close() {
      closing ??= (async () => {
        if (!shared) await browser.close().catch(() => {});
        await server.close();
      })();
      return closing;
    },
  };
}
