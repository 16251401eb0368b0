// The reaper (infra/reaper.js): what a Node process that is killed leaves behind. A child Node
// launches Chromium and registers a folder, then is killed with SIGKILL, which no handler of its
// own can see: the browser's process group, its throw-away profile and the folder must go.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { throwAwayProfile } from '../../infra/reaper.js';
import { REPO_ROOT } from '../../infra/browser.js';
import { alive } from '../harness/alive.js';

const tmp = os.tmpdir();
const cases = [
  {
    name: "Chromium's throw-away profile",
    args: ['--no-sandbox', `--user-data-dir=${tmp}/puppeteer_dev_chrome_profile-Ab12`],
    want: `${tmp}/puppeteer_dev_chrome_profile-Ab12`,
  },
  {
    name: "Firefox's throw-away profile",
    args: ['--no-remote', '--profile', `${tmp}/puppeteer_dev_firefox_profile-Zz9`],
    want: `${tmp}/puppeteer_dev_firefox_profile-Zz9`,
  },
  { name: 'a profile the caller gave', args: ['--user-data-dir=/home/me/chrome'], want: null },
  { name: 'a puppeteer-like name outside the temporary folder', args: ['--user-data-dir=/home/me/puppeteer_dev_x'], want: null },
  { name: 'no profile', args: ['--headless'], want: null },
];
for (const { name, args, want } of cases) {
  test(`throwAwayProfile: ${name}`, () => assert.equal(throwAwayProfile(args), want));
}

const CHILD = `
import fs from 'node:fs';
import { launchBrowser } from './infra/browser.js';
import { removeWithProcess } from './infra/reaper.js';
const folder = fs.mkdtempSync(process.argv[1]);
removeWithProcess(folder);
const browser = await launchBrowser();
const child = browser.process();
console.log(JSON.stringify({ pid: child.pid, args: child.spawnargs, folder }));
setInterval(() => {}, 1000);
`;

test('a Node killed with SIGKILL leaves no browser, no throw-away profile and no registered folder', async () => {
  const child = spawn(process.execPath, ['--input-type=module', '-e', CHILD, path.join(tmp, 'shader-lab-reaper-test-')], {
    cwd: REPO_ROOT,
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const line = await new Promise((resolve, reject) => {
    let text = '';
    child.stdout.on('data', (d) => {
      text += d;
      if (text.includes('\n')) resolve(text.split('\n')[0]);
    });
    child.on('exit', (code) => reject(new Error(`the child exited (${code}) before launching its browser`)));
  });
  const { pid, args, folder } = JSON.parse(line);
  const profile = throwAwayProfile(args);
  assert.ok(profile && fs.existsSync(profile), `no throw-away profile among ${args.join(' ')}`);
  assert.ok(fs.existsSync(folder));
  child.kill('SIGKILL');
  const deadline = Date.now() + 20_000;
  while (Date.now() < deadline && (alive(pid) || fs.existsSync(profile) || fs.existsSync(folder)))
    await new Promise((r) => setTimeout(r, 100));
  assert.equal(alive(pid), false, 'the browser outlived its Node');
  assert.equal(fs.existsSync(profile), false, `${profile} outlived its browser`);
  assert.equal(fs.existsSync(folder), false, `${folder} outlived its Node`);
});
