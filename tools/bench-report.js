#!/usr/bin/env node
// npm run bench:report [-- --grading DIR | --handins N] [--runs R] [--screenshot PNG]: how heavy
// report.html is and how fast Chromium opens it, and where its summary and class table end at
// 1366×768; without --grading, grades the grading benchmark's
// class of N hand-ins (default 100) first.
// Exit codes: 0 measured, 1 could not measure, 2 bad arguments.
import { parseArgs } from 'node:util';
import { measureReport, gradeClass, reportTable } from '../research/bench/report-page.js';

const USAGE = 'usage: npm run bench:report -- [--grading DIR | --handins N] [--runs R] [--screenshot PNG]';
let values;
try {
  ({ values } = parseArgs({
    options: {
      grading: { type: 'string' },
      handins: { type: 'string', default: '100' },
      runs: { type: 'string', default: '5' },
      screenshot: { type: 'string' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`bench-report: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const [count, runs] = [Number(values.handins), Number(values.runs)];
if (values.help || !(Number.isInteger(count) && count >= 1) || !(Number.isInteger(runs) && runs >= 1)) {
  console.error(values.help ? USAGE : `bench-report: --handins and --runs must be whole numbers >= 1\n${USAGE}`);
  process.exit(values.help ? 0 : 2);
}
let graded = null;
try {
  if (!values.grading) graded = await gradeClass({ count });
  const m = await measureReport({ grading: values.grading ?? graded.grading, runs, screenshot: values.screenshot ?? null });
  console.log(reportTable(m));
} catch (err) {
  console.error(`bench-report: ${err.message}`);
  process.exit(1);
} finally {
  graded?.dispose();
}
