#!/usr/bin/env node
// npm run bench:grading [-- --handins N] [--jobs 1,2]: grades a class of N hand-ins built from
// the solution and its variants with each --jobs, and prints seconds per hand-in and per render,
// the projection for 100 hand-ins and the load average (research/bench/grading.js).
// Exit codes: 0 measured, 1 the grader could not run, 2 bad arguments.
import { parseArgs } from 'node:util';
import { benchGrading, gradingTable } from '../research/bench/grading.js';

const USAGE = 'usage: npm run bench:grading -- [--handins N (>= 1, default 20)] [--jobs 1,2]';
let values;
try {
  ({ values } = parseArgs({ options: { handins: { type: 'string', default: '20' }, jobs: { type: 'string', default: '1,2' }, help: { type: 'boolean', short: 'h' } } }));
} catch (err) {
  console.error(`tools/bench-grading.js: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const count = Number(values.handins);
const jobsList = values.jobs.split(',').map(Number);
if (values.help || !(Number.isInteger(count) && count >= 1) || !jobsList.every((j) => Number.isInteger(j) && j >= 1)) {
  console.error(values.help ? USAGE : `tools/bench-grading.js: --handins and each --jobs must be whole numbers >= 1\n${USAGE}`);
  process.exit(values.help ? 0 : 2);
}

try {
  const rows = await benchGrading({
    count, jobsList,
    onLine: (r) => console.error(`--jobs ${r.jobs}: ${r.handins} hand-ins in ${r.seconds.toFixed(1)} s (${r.perHandin.toFixed(2)} s each after ${r.startup.toFixed(1)} s of start-up)`),
  });
  console.log(gradingTable(rows));
} catch (err) {
  console.error(err.message.startsWith('tools/') ? err.message : `tools/bench-grading.js: ${err.message}`);
  process.exit(1);
}
