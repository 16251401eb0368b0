#!/usr/bin/env node
// npm run bench [-- --frames 31] [--pages phong,normalMapping,envMapping] [--no-loads]
// [--no-engines] [--no-screenshots] [--out research/bench]: the accuracy / speed trade of each lesson, as one
// table per page (runBench), also written to the bench's RESULTS.md.
// Exit codes: 0 measured, 1 a page or the browser failed, 2 bad arguments.
import path from 'node:path';
import { parseArgs } from 'node:util';
import { REPO_ROOT } from '../infra/browser.js';
import { PAGES } from '../research/bench/rows.js';
import { runBench } from '../research/bench/run.js';

const USAGE =
  'usage: npm run bench -- [--frames N] [--pages phong,normalMapping,envMapping] [--no-loads] [--no-engines] [--no-screenshots] [--out DIR]';
let args;
try {
  ({ values: args } = parseArgs({
    options: {
      frames: { type: 'string', default: '31' },
      pages: { type: 'string', default: PAGES.join(',') },
      out: { type: 'string', default: path.join(REPO_ROOT, 'research/bench') },
      'no-loads': { type: 'boolean', default: false },
      'no-engines': { type: 'boolean', default: false },
      'no-screenshots': { type: 'boolean', default: false },
    },
  }));
} catch (err) {
  console.error(`bench: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const frames = Number(args.frames);
const pages = args.pages.split(',');
const unknown = pages.filter((p) => !PAGES.includes(p));
if (!(Number.isInteger(frames) && frames >= 1) || unknown.length) {
  console.error(
    `bench: ${unknown.length ? `unknown page '${unknown[0]}' (known: ${PAGES.join(', ')})` : `--frames must be a whole number >= 1, got '${args.frames}'`}\n${USAGE}`,
  );
  process.exit(2);
}
try {
  console.log(
    await runBench({
      frames,
      pages,
      out: path.resolve(args.out),
      loads: !args['no-loads'],
      engineFrames: !args['no-engines'],
      screenshots: !args['no-screenshots'],
      log: (...a) => console.error('bench:', ...a),
    }),
  );
} catch (err) {
  console.error(err);
  process.exit(1);
}
