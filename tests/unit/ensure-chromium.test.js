// Which Chromium the tests launch (findChromium): CHROMIUM_PATH alone when set, else
// Debian's headless shell, else the full browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { findChromium, HEADLESS_SHELL_PATH, DEFAULT_CHROMIUM_PATH } from '../../infra/chromium.js';

const CASES = [
  {
    name: 'both installed: the headless shell',
    env: {},
    present: [HEADLESS_SHELL_PATH, DEFAULT_CHROMIUM_PATH],
    found: HEADLESS_SHELL_PATH,
  },
  { name: 'only the full browser', env: {}, present: [DEFAULT_CHROMIUM_PATH], found: DEFAULT_CHROMIUM_PATH },
  { name: 'only the headless shell', env: {}, present: [HEADLESS_SHELL_PATH], found: HEADLESS_SHELL_PATH },
  { name: 'neither', env: {}, present: [], found: null },
  {
    name: 'CHROMIUM_PATH wins over both',
    env: { CHROMIUM_PATH: '/opt/chrome/chrome' },
    present: ['/opt/chrome/chrome', HEADLESS_SHELL_PATH, DEFAULT_CHROMIUM_PATH],
    found: '/opt/chrome/chrome',
  },
  {
    name: 'CHROMIUM_PATH missing: no fallback to the system ones',
    env: { CHROMIUM_PATH: '/opt/chrome/chrome' },
    present: [HEADLESS_SHELL_PATH, DEFAULT_CHROMIUM_PATH],
    found: null,
  },
];

for (const { name, env, present, found } of CASES) {
  test(`findChromium: ${name}`, () => {
    assert.equal(
      findChromium(env, (file) => present.includes(file)),
      found,
    );
  });
}
