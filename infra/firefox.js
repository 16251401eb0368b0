// The second engine: Debian's Firefox ESR driven by puppeteer-core over WebDriver BiDi, headful
// under an Xvfb of its own (Mesa's llvmpipe gives it WebGL 2 there; headless Firefox has no
// WebGL on this machine), or headless when a test wants a page without WebGL.
// startLab({ engine: 'firefox' }) serves the pages to it, and openPage opens them as it
// does in Chromium. puppeteer drives Firefox over WebDriver
// BiDi by default with `browser: 'firefox'` (pptr.dev, "WebDriver BiDi support"); puppeteer-core downloads no
// browser and needs an `executablePath` (node_modules/puppeteer-core/lib/esm/puppeteer/node/
// FirefoxLauncher.js). puppeteer-core is pinned at 24.43.1, the last release for Node 20 (25+
// needs Node >= 22.12).
import fs from 'node:fs';
import { spawn } from 'node:child_process';
import puppeteer from 'puppeteer-core';
import { settleWithin } from './timeout.js';
import { reapWithProcess } from './reaper.js';

export const FIREFOX_CANDIDATE = '/usr/bin/firefox-esr';
export const XVFB = '/usr/bin/Xvfb';
const LAUNCH_TIMEOUT_MS = 180_000; // BiDi's first connection took 34-49 s here with the load at 30
const XVFB_TIMEOUT_MS = 30_000;

// Prefs written into the throw-away profile (puppeteer's createProfile adds its own, which
// already turn off updates, telemetry and first-run pages).
export const FIREFOX_PREFS = {
  // One CSS pixel per device pixel whatever Xvfb's DPI, as Chromium's headless shell has it (README "Test API": `size`).
  'layout.css.devPixelsPerPx': '1.0',
  // performance.now() to the microsecond instead of Firefox's default 1 ms steps, so frame times
  // of a few milliseconds can be measured (the benchmarks, the Firefox engine tests).
  'privacy.reduceTimerPrecision': false,
  // Nimbus and Remote Settings call home at startup and log sync failures when offline.
  'app.normandy.enabled': false,
  'messaging-system.rsexperimentloader.enabled': false,
  'services.settings.server': 'data:,',
};

// Which Mesa rasteriser draws Firefox's WebGL under Xvfb: llvmpipe, Mesa's default software
// driver, or softpipe, its reference rasteriser (another texture filter and no MSAA shortcuts:
// a second "other GPU" for the self-check's calibration). Mesa picks the Gallium driver from
// GALLIUM_DRIVER when LIBGL_ALWAYS_SOFTWARE is set (docs.mesa3d.org, "Environment Variables");
// Firefox reports the real renderer string only with webgl.sanitize-unmasked-renderer off.
export const FIREFOX_GL = {
  llvmpipe: { env: {}, prefs: {} },
  softpipe: {
    env: { GALLIUM_DRIVER: 'softpipe', LIBGL_ALWAYS_SOFTWARE: '1' },
    prefs: { 'webgl.sanitize-unmasked-renderer': false },
  },
};

/** The rasteriser to launch: `gl`, else FIREFOX_GL in the environment, else llvmpipe. */
export function firefoxGl(gl, env = process.env) {
  const name = gl ?? (env.FIREFOX_GL || 'llvmpipe');
  if (!FIREFOX_GL[name])
    throw new Error(`firefox: unknown gl "${name}" (known: ${Object.keys(FIREFOX_GL).join(', ')}); set FIREFOX_GL to one of them`);
  return name;
}

/** FIREFOX_PATH, else /usr/bin/firefox-esr when it exists, else null. */
export function findFirefox(env = process.env) {
  if (env.FIREFOX_PATH) return env.FIREFOX_PATH;
  return fs.existsSync(FIREFOX_CANDIDATE) ? FIREFOX_CANDIDATE : null;
}

// Every child this module starts, killed when Node exits: on a normal end by the 'exit' handler
// ('exit' handlers may only do synchronous work; process.kill is synchronous), and when Node is
// killed by the reaper, so neither a failed test file nor a cut run leaves an
// Xvfb or a Firefox behind. Firefox is driven over a WebSocket (puppeteer has no pipe for it),
// so only the reaper stops it when Node dies.
const children = new Set();
process.on('exit', () => {
  for (const child of children) child.kill('SIGKILL');
});
/** Process ids of the Xvfb and Firefox processes this module started that are still running. */
export function running() {
  return [...children].filter((child) => child.exitCode === null && child.signalCode === null).map((child) => child.pid);
}
function track(child) {
  reapWithProcess(child);
  children.add(child);
  child.once('exit', () => children.delete(child));
  return child;
}
function stopChild(child, ms = 5000) {
  if (!child || child.exitCode !== null || child.signalCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    const timer = setTimeout(() => child.kill('SIGKILL'), ms);
    child.once('exit', () => {
      clearTimeout(timer);
      resolve();
    });
    child.kill('SIGTERM');
  });
}

/**
 * Starts Xvfb on a display number it picks itself: `-displayfd` makes the server choose a free
 * display and write its number once it accepts connections (Xserver(1)), so two sessions (or
 * two engineers) never race for `:99`. Resolves { display: ':N', child, stop() }.
 */
export function startXvfb({ screen = '1280x1024x24' } = {}) {
  const child = track(
    spawn(XVFB, ['-displayfd', '3', '-screen', '0', screen, '-nolisten', 'tcp', '-noreset'], {
      stdio: ['ignore', 'ignore', 'pipe', 'pipe'],
    }),
  );
  let stderr = '';
  child.stderr.on('data', (chunk) => (stderr = (stderr + chunk).slice(-2000)));
  return new Promise((resolve, reject) => {
    const fail = (why) => {
      clearTimeout(timer);
      stopChild(child).then(() =>
        reject(new Error(`firefox: Xvfb ${why}${stderr ? `:\n${stderr}` : ''}\nInstall it with \`apt-get install xvfb\`.`)),
      );
    };
    const timer = setTimeout(() => fail(`gave no display within ${XVFB_TIMEOUT_MS / 1000} s`), XVFB_TIMEOUT_MS);
    child.once('error', (err) => fail(`could not start (${err.message})`));
    child.once('exit', (code, signal) => fail(`exited (${signal ?? `code ${code}`}) before giving a display`));
    let out = '';
    child.stdio[3].on('data', (chunk) => {
      out += chunk;
      if (!out.includes('\n')) return;
      clearTimeout(timer);
      child.removeAllListeners('exit');
      resolve({ display: `:${out.trim()}`, child, stop: () => stopChild(child) });
    });
  });
}

/**
 * Launches Firefox: headful on a fresh Xvfb (WebGL 2 through Mesa: `gl`, a FIREFOX_GL name,
 * default FIREFOX_GL from the environment, else llvmpipe), or `headless: true` without one.
 * `prefs` are added to FIREFOX_PREFS and the rasteriser's. Resolves { browser, version, gl,
 * display, close() }; close() stops Firefox, then its Xvfb, and is idempotent.
 */
export async function launchFirefox({
  executablePath = findFirefox(),
  headless = false,
  prefs = {},
  args = [],
  gl: glName,
  timeout = LAUNCH_TIMEOUT_MS,
} = {}) {
  const gl = firefoxGl(glName);
  if (!executablePath) {
    throw new Error(`firefox: Firefox not found at ${FIREFOX_CANDIDATE}; \`apt-get install firefox-esr\` or set FIREFOX_PATH`);
  }
  const xvfb = headless ? null : await startXvfb();
  const env = { ...process.env, ...FIREFOX_GL[gl].env };
  if (xvfb) env.DISPLAY = xvfb.display;
  else delete env.DISPLAY; // headless means no X at all, even when the caller's shell has one
  let browser;
  try {
    browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath,
      headless,
      env,
      args,
      timeout,
      protocolTimeout: timeout,
      // null: puppeteer would otherwise call setViewport on every page; pages are sized by `size=`.
      defaultViewport: null,
      handleSIGINT: false,
      handleSIGTERM: false,
      handleSIGHUP: false,
      extraPrefsFirefox: { ...FIREFOX_PREFS, ...FIREFOX_GL[gl].prefs, ...prefs },
    });
  } catch (err) {
    await xvfb?.stop();
    throw new Error(
      `firefox: could not launch ${executablePath}${xvfb ? ` on Xvfb ${xvfb.display}` : ' headless'}: ${err.message.split('\n')[0]}\n` +
        `Check that \`${executablePath} --version\` works (apt-get install firefox-esr).`,
      { cause: err },
    );
  }
  const firefox = browser.process();
  if (firefox) track(firefox);
  let closing;
  // Bounded: a Firefox that does not answer browser.close() is killed (stopChild), then its X.
  const close = () => {
    closing ??= (async () => {
      await settleWithin(browser.close(), 10_000);
      await stopChild(firefox);
      await xvfb?.stop();
    })();
    return closing;
  };
  let version;
  try {
    version = await browser.version();
  } catch (err) {
    await close();
    throw new Error(`firefox: ${executablePath} started but did not answer over WebDriver BiDi: ${err.message.split('\n')[0]}`, {
      cause: err,
    });
  }
  return { browser, version, gl, display: xvfb?.display ?? null, close };
}
