#!/usr/bin/env node
// npm run handin -- --group NN --readme FILE [--dir KIT] [--out DIR]
// The hand-in page's zip from the command line (the same buildHandin as the page). It does
// not compile the shaders (that needs a browser): open the hand-in page (index.html here) for that check.
// Exit codes: 0 zip written, 1 refused (what to fix is printed), 2 bad arguments.
import fs from 'node:fs';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { LESSONS } from '../lesson/pages.js';
import { buildHandin } from './bundle.js';

const USAGE = 'usage: npm run handin -- --group NN --readme FILE [--dir KIT_FOLDER] [--out DIR]';
const say = ({ es, en }) => `  - ${en}\n    ${es}`;

let values;
try {
  ({ values } = parseArgs({
    options: {
      group: { type: 'string' },
      readme: { type: 'string' },
      dir: { type: 'string', default: '.' },
      out: { type: 'string' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`hand-in: ${err.message}\n${USAGE}`);
  process.exit(2);
}
if (values.help || !values.group || !values.readme) {
  console.error(values.help ? USAGE : `hand-in: --group and --readme are required\n${USAGE}`);
  process.exit(values.help ? 0 : 2);
}

const dir = path.resolve(values.dir);
let readme;
try {
  readme = fs.readFileSync(values.readme, 'utf8');
} catch (err) {
  console.error(`hand-in: cannot read the readme ${values.readme}: ${err.code ?? err.message}\n${USAGE}`);
  process.exit(2);
}
const pages = {};
for (const name of LESSONS) {
  const file = path.join(dir, name);
  if (fs.existsSync(file)) pages[name] = fs.readFileSync(file, 'utf8');
}
const manifestFile = path.join(dir, 'handin/kit-manifest.json');
const manifest = fs.existsSync(manifestFile) ? JSON.parse(fs.readFileSync(manifestFile, 'utf8')) : null;

const { fileName, bytes, problems, warnings } = buildHandin({ group: values.group, pages, readme, manifest });
if (warnings.length) console.error(`hand-in: warnings:\n${warnings.map(say).join('\n')}`);
if (problems.length) {
  console.error(`hand-in: no zip written; fix these first:\n${problems.map(say).join('\n')}`);
  process.exit(1);
}
const outFile = path.join(path.resolve(values.out ?? dir), fileName);
fs.writeFileSync(outFile, bytes);
console.log(`wrote ${outFile} (${LESSONS.join(', ')}, README.md). Shaders were not compiled here: open handin/index.html to check them.`);
