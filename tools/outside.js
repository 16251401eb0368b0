#!/usr/bin/env node
// npm run outside -- SOURCE... [--out DIR] [--label LABEL]
// Builds (or adds to) a folder of pages from elsewhere for npm run grade -- --against DIR: each
// SOURCE a git address or local repository (cloned at its last commit), a zip (an earlier
// year's Moodle download) or a folder, recorded in DIR/outside.json (fetchOutside).
// Exit codes: 0 written, 1 could not (the message says why), 2 bad arguments.
import path from 'node:path';
import { parseArgs } from 'node:util';
import { fetchOutside } from '../course/similarity/fetch.js';

const USAGE =
  'usage: npm run outside -- SOURCE... [--out DIR] [--label LABEL]   (SOURCE: git address, zip or folder; default DIR: outside)';
let args;
try {
  args = parseArgs({
    allowPositionals: true,
    options: { out: { type: 'string', default: 'outside' }, label: { type: 'string' }, help: { type: 'boolean', short: 'h' } },
  });
} catch (err) {
  console.error(`outside: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const { values: v, positionals } = args;
if (v.help || positionals.length === 0) {
  console.error(v.help ? USAGE : `outside: give at least one source\n${USAGE}`);
  process.exit(v.help ? 0 : 2);
}
try {
  for (const e of fetchOutside({ out: path.resolve(v.out), sources: positionals, label: v.label ?? null }))
    console.log(
      `outside: ${e.source} -> ${path.join(v.out, e.folder)} (label ${e.label}${e.commit ? `, commit ${e.commit.slice(0, 12)}` : ''})`,
    );
} catch (err) {
  console.error(`outside: ${err.message}`);
  process.exit(1);
}
