#!/usr/bin/env node
// First step of `npm test`: the browser tests drive the system Chromium through playwright-core
// (which cannot download its own browser here), so make sure one is installed before they run.
// Also exports findChromium() for infra/browser.js, so both agree on which binary is used.
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

export const DEFAULT_CHROMIUM_PATH = '/usr/bin/chromium';
const INSTALL_HINT =
  'install it with: sudo apt-get install chromium   (or set CHROMIUM_PATH to a Chromium/Chrome binary)';

function isExecutable(file) {
  try {
    fs.accessSync(file, fs.constants.X_OK);
    return fs.statSync(file).isFile();
  } catch {
    return false;
  }
}

/** The path Chromium is looked for at: CHROMIUM_PATH if set, else /usr/bin/chromium. */
export function chromiumCandidate(env = process.env) {
  return env.CHROMIUM_PATH || DEFAULT_CHROMIUM_PATH;
}

/** Path of an executable Chromium, or null when there is none. */
export function findChromium(env = process.env) {
  const candidate = chromiumCandidate(env);
  return isExecutable(candidate) ? candidate : null;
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
  const found = findChromium();
  if (found) {
    console.log(`ensure-chromium: using ${found}`);
    return;
  }
  if (process.env.CHROMIUM_PATH) {
    // An explicit path is the user's choice: installing the Debian package would not fix it.
    fail(`CHROMIUM_PATH=${process.env.CHROMIUM_PATH} is not an executable file; fix it or unset it to use ${DEFAULT_CHROMIUM_PATH}`);
  }
  const isRoot = process.getuid?.() === 0;
  if (!isRoot || !onPath('apt-get')) {
    fail(`Chromium not found at ${DEFAULT_CHROMIUM_PATH}; ${INSTALL_HINT}`);
  }
  console.log(`ensure-chromium: Chromium not found at ${DEFAULT_CHROMIUM_PATH}, installing it with apt-get`);
  // The lock timeout lets this wait for an apt run already in progress instead of failing on its lock.
  const ok = run('apt-get', ['update']) &&
    run('apt-get', ['install', '-y', '-o', 'DPkg::Lock::Timeout=600', 'chromium']);
  if (!ok) fail(`apt-get could not install chromium; ${INSTALL_HINT}`);
  const installed = findChromium();
  if (!installed) fail(`apt-get finished but ${DEFAULT_CHROMIUM_PATH} is still missing; ${INSTALL_HINT}`);
  console.log(`ensure-chromium: installed ${installed}`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main();
}
