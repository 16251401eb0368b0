// engines() and missing(): which engines run, from what is installed and the ENGINES override.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { engines, missing } from '../../infra/engines.js';
import { FIREFOX_CANDIDATE, XVFB } from '../../infra/firefox.js';

const ALL = [FIREFOX_CANDIDATE, XVFB];

const CASES = [
  { name: 'both installed, no override', env: {}, files: ALL, expect: ['chromium', 'firefox'] },
  { name: 'no Xvfb: Chromium only', env: {}, files: [FIREFOX_CANDIDATE], expect: ['chromium'] },
  { name: 'no Firefox: Chromium only', env: {}, files: [XVFB], expect: ['chromium'] },
  {
    name: 'FIREFOX_PATH elsewhere',
    env: { FIREFOX_PATH: '/opt/ff/firefox' },
    files: ['/opt/ff/firefox', XVFB],
    expect: ['chromium', 'firefox'],
  },
  { name: 'ENGINES=chromium', env: { ENGINES: 'chromium' }, files: ALL, expect: ['chromium'] },
  { name: 'ENGINES=firefox', env: { ENGINES: 'firefox' }, files: ALL, expect: ['firefox'] },
  { name: 'ENGINES in any order, spaces, case', env: { ENGINES: ' Firefox , chromium' }, files: ALL, expect: ['chromium', 'firefox'] },
  { name: 'ENGINES empty: as unset', env: { ENGINES: '' }, files: [], expect: ['chromium'] },
  {
    name: 'ENGINES=firefox without Xvfb',
    env: { ENGINES: 'firefox' },
    files: [FIREFOX_CANDIDATE],
    throws: /ENGINES=firefox: Firefox needs \/usr\/bin\/Xvfb \(apt-get install xvfb\)/,
  },
  { name: 'ENGINES=firefox with nothing', env: { ENGINES: 'firefox' }, files: [], throws: /firefox-esr.*and .*xvfb/ },
  {
    name: 'unknown engine',
    env: { ENGINES: 'chromium,webkit' },
    files: ALL,
    throws: /unknown engine "webkit" \(known: chromium, firefox\)/,
  },
];

for (const { name, env, files, expect, throws } of CASES) {
  test(`engines: ${name}`, () => {
    const fileExists = (file) => files.includes(file);
    if (throws) assert.throws(() => engines({ env, fileExists }), throws);
    else assert.deepEqual(engines({ env, fileExists }), expect);
  });
}

test('engines: missing() names what to install, and nothing for Chromium', () => {
  assert.equal(missing('chromium', { env: {}, fileExists: () => false }), null);
  assert.equal(missing('firefox', { env: {}, fileExists: () => true }), null);
  assert.match(missing('firefox', { env: {}, fileExists: () => false }), /apt-get install firefox-esr.*apt-get install xvfb/);
});
