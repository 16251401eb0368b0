// Which browser engines the tests run on this machine: Chromium always (npm test installs it
// first), Firefox when Firefox ESR and Xvfb are both installed (the Firefox launcher renders
// headful on Xvfb: headless Firefox has no WebGL here). ENGINES=chromium, =firefox or
// =chromium,firefox runs only those; naming an engine that is missing is an error, not a skip,
// so a CI that asked for Firefox cannot pass without it.
import fs from 'node:fs';
import { FIREFOX_CANDIDATE, XVFB } from './firefox.js';

export const ENGINES = ['chromium', 'firefox'];

const exists = (file) => fs.existsSync(file);

/** Why `engine` cannot run here (what to install), or null when it can. */
export function missing(engine, { env = process.env, fileExists = exists } = {}) {
  if (engine === 'chromium') return null;
  if (engine !== 'firefox') return `unknown engine "${engine}" (known: ${ENGINES.join(', ')})`;
  const firefox = env.FIREFOX_PATH || FIREFOX_CANDIDATE;
  const absent = [];
  if (!fileExists(firefox)) absent.push(`${firefox} (apt-get install firefox-esr, or set FIREFOX_PATH)`);
  if (!fileExists(XVFB)) absent.push(`${XVFB} (apt-get install xvfb)`);
  return absent.length ? `Firefox needs ${absent.join(' and ')}` : null;
}

/**
 * The engines to run, in ENGINES order. Without ENGINES in `env`: every engine that can run.
 * With it: exactly those named; throws when one is unknown or cannot run here.
 */
export function engines({ env = process.env, fileExists = exists } = {}) {
  const wanted = (env.ENGINES ?? '')
    .split(',')
    .map((name) => name.trim().toLowerCase())
    .filter(Boolean);
  if (!wanted.length) return ENGINES.filter((engine) => !missing(engine, { env, fileExists }));
  const problems = wanted.map((engine) => missing(engine, { env, fileExists })).filter(Boolean);
  if (problems.length) throw new Error(`engines: ENGINES=${env.ENGINES}: ${problems.join('; ')}`);
  return ENGINES.filter((engine) => wanted.includes(engine));
}
