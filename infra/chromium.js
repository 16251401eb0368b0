// Which Chromium the tools and tests launch, and installing it when it is missing (the first
// step of `npm test`, its ensure-chromium tool): puppeteer-core downloads no browser, so the
// system's is used.
//
// Debian's chromium-headless-shell first: the same Chromium build (version, ANGLE, SwiftShader)
// without the desktop browser around it, so it renders the same bytes (every reference of
// tests/references matches exactly in both) at a third of the cost: the full browser also
// starts a WebUI renderer and runs its UI in the browser process (README "Tests").
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';

export const HEADLESS_SHELL_PATH = '/usr/bin/chromium-headless-shell';
export const DEFAULT_CHROMIUM_PATH = '/usr/bin/chromium';
export const INSTALL_HINT =
  'install it with: sudo apt-get install chromium-headless-shell   (or chromium; or set CHROMIUM_PATH to a Chromium/Chrome binary)';

function isExecutable(file) {
  try {
    fs.accessSync(file, fs.constants.X_OK);
    return fs.statSync(file).isFile();
  } catch {
    return false;
  }
}

/** Where Chromium is looked for, in order: CHROMIUM_PATH alone if set, else the headless shell, then the full browser. */
export function chromiumCandidates(env = process.env) {
  return env.CHROMIUM_PATH ? [env.CHROMIUM_PATH] : [HEADLESS_SHELL_PATH, DEFAULT_CHROMIUM_PATH];
}

/** The candidates as one phrase, for messages saying where Chromium was looked for. */
export function chromiumCandidate(env = process.env) {
  return chromiumCandidates(env).join(' or ');
}

/** Path of the first executable candidate, or null when there is none. */
export function findChromium(env = process.env, executable = isExecutable) {
  return chromiumCandidates(env).find((file) => executable(file)) ?? null;
}

/** Why ensureChromium found no Chromium; `code` says which way (the ensure-chromium tool's exit codes). */
export class ChromiumMissing extends Error {
  constructor(code, message) {
    super(`chromium: ${message}`);
    this.name = 'ChromiumMissing';
    this.code = code; // 'bad-path': CHROMIUM_PATH is not executable; 'absent': none found or installed
  }
}

function onPath(command, env) {
  return (env.PATH ?? '').split(path.delimiter).some((dir) => dir && isExecutable(path.join(dir, command)));
}

function run(command, args, env, log) {
  log(`$ ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, { stdio: 'inherit', env: { ...env, DEBIAN_FRONTEND: 'noninteractive' } });
  return result.status === 0;
}

/**
 * Finds Chromium, installing Debian's headless shell with apt-get when running as root and none
 * is there. Resolves the path used; `log` hears what was done. Throws ChromiumMissing.
 */
export function ensureChromium({ env = process.env, log = () => {} } = {}) {
  if (env.CHROMIUM_PATH) {
    // An explicit path is the user's choice: installing the Debian package would not fix it.
    if (!findChromium(env))
      throw new ChromiumMissing(
        'bad-path',
        `CHROMIUM_PATH=${env.CHROMIUM_PATH} is not an executable file; fix it or unset it to use ${chromiumCandidate({})}`,
      );
    log(`using ${env.CHROMIUM_PATH}`);
    return env.CHROMIUM_PATH;
  }
  if (isExecutable(HEADLESS_SHELL_PATH)) {
    log(`using ${HEADLESS_SHELL_PATH}`);
    return HEADLESS_SHELL_PATH;
  }
  const canInstall = process.getuid?.() === 0 && onPath('apt-get', env);
  // The lock timeout lets this wait for an apt run already in progress instead of failing on its lock.
  const installed =
    canInstall &&
    run('apt-get', ['update'], env, log) &&
    run('apt-get', ['install', '-y', '-o', 'DPkg::Lock::Timeout=600', 'chromium-headless-shell'], env, log) &&
    isExecutable(HEADLESS_SHELL_PATH);
  if (installed) {
    log(`installed ${HEADLESS_SHELL_PATH}`);
    return HEADLESS_SHELL_PATH;
  }
  if (isExecutable(DEFAULT_CHROMIUM_PATH)) {
    // The full browser renders the same bytes; only the suite takes longer.
    log(`using ${DEFAULT_CHROMIUM_PATH} (${HEADLESS_SHELL_PATH} would run the browser tests about twice as fast: ${INSTALL_HINT})`);
    return DEFAULT_CHROMIUM_PATH;
  }
  throw new ChromiumMissing('absent', `Chromium not found at ${chromiumCandidate(env)}; ${INSTALL_HINT}`);
}
