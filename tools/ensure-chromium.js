#!/usr/bin/env node
// First step of `npm test`: the browser tests drive the system Chromium through playwright-core
// (which cannot download its own browser here), so make sure one is installed before they run.
// Also exports findChromium() for infra/browser.js, so both agree on which binary is used.
//
// Debian's chromium-headless-shell first: the same Chromium build (version, ANGLE, SwiftShader)
// without the desktop browser around it, so it renders the same bytes (every reference of
// tests/references matches exactly in both) at a third of the cost. Measured on an idle 2-core
// machine: a launch 1.1 CPU-seconds instead of 2.6, a lesson page opened 1.5 instead of 4.6 (the
// full browser also starts a WebUI renderer and runs its UI in the browser process). It is the
// build playwright itself runs for headless Chromium (chromium-headless-shell).
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

export const HEADLESS_SHELL_PATH = '/usr/bin/chromium-headless-shell';
export const DEFAULT_CHROMIUM_PATH = '/usr/bin/chromium';
const INSTALL_HINT =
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

/** The first candidate, for messages saying where Chromium was looked for. */
export function chromiumCandidate(env = process.env) {
  return chromiumCandidates(env).join(' or ');
}

/** Path of the first executable candidate, or null when there is none. */
export function findChromium(env = process.env, executable = isExecutable) {
  return chromiumCandidates(env).find((file) => executable(file)) ?? null;
}

function onPath(command) {
  return (process.env.PATH ?? '').split(path.delimiter).some((dir) => dir && isExecutable(path.join(dir, command)));
}

function run(command, args) {
  console.log(`ensure-chromium: $ ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, {
    stdio: 'inherit',
    env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
  });
  return result.status === 0;
}

function fail(message) {
  console.error(`tools/ensure-chromium.js: ${message}`);
  process.exit(1);
}

function main() {
  if (process.env.CHROMIUM_PATH) {
    // An explicit path is the user's choice: installing the Debian package would not fix it.
    if (!findChromium()) fail(`CHROMIUM_PATH=${process.env.CHROMIUM_PATH} is not an executable file; fix it or unset it to use ${chromiumCandidate({})}`);
    console.log(`ensure-chromium: using ${process.env.CHROMIUM_PATH}`);
    return;
  }
  if (isExecutable(HEADLESS_SHELL_PATH)) {
    console.log(`ensure-chromium: using ${HEADLESS_SHELL_PATH}`);
    return;
  }
  const canInstall = process.getuid?.() === 0 && onPath('apt-get');
  // The lock timeout lets this wait for an apt run already in progress instead of failing on its lock.
  const installed = canInstall &&
    run('apt-get', ['update']) &&
    run('apt-get', ['install', '-y', '-o', 'DPkg::Lock::Timeout=600', 'chromium-headless-shell']) &&
    isExecutable(HEADLESS_SHELL_PATH);
  if (installed) {
    console.log(`ensure-chromium: installed ${HEADLESS_SHELL_PATH}`);
    return;
  }
  if (isExecutable(DEFAULT_CHROMIUM_PATH)) {
    // The full browser renders the same bytes; only the suite takes longer.
    console.log(`ensure-chromium: using ${DEFAULT_CHROMIUM_PATH} (${HEADLESS_SHELL_PATH} would run the browser tests about twice as fast: ${INSTALL_HINT})`);
    return;
  }
  fail(`Chromium not found at ${chromiumCandidate()}; ${INSTALL_HINT}`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main();
}
