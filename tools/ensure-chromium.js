#!/usr/bin/env node
// First step of `npm test`: make sure a Chromium is installed before the browser tests run
// (ensureChromium finds it, and installs Debian's headless shell as root).
// Exit codes: 0 found (or installed), 1 none found and none could be installed,
// 2 bad usage, 3 CHROMIUM_PATH is set but not an executable file.
import { ensureChromium, ChromiumMissing } from '../infra/chromium.js';

const USAGE =
  'usage: node tools/ensure-chromium.js   (finds Chromium: CHROMIUM_PATH, else /usr/bin/chromium-headless-shell, else /usr/bin/chromium; as root, installs the headless shell with apt-get)';
const EXIT = { absent: 1, usage: 2, 'bad-path': 3 };

const args = process.argv.slice(2);
if (args.includes('--help') || args.includes('-h')) {
  console.log(USAGE);
} else if (args.length) {
  console.error(`ensure-chromium: unknown argument ${args[0]}\n${USAGE}`);
  process.exit(EXIT.usage);
} else {
  try {
    ensureChromium({ log: (line) => console.log(`ensure-chromium: ${line}`) });
  } catch (err) {
    if (!(err instanceof ChromiumMissing)) throw err;
    console.error(`ensure-chromium: ${err.message}`);
    process.exit(EXIT[err.code]);
  }
}
