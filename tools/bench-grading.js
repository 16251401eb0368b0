#!/usr/bin/env node
// npm run bench:grading [-- --handins N] [--jobs 1,2] [--class mixed [--only 24,81]] [--baseline]:
// grades a class of N hand-ins built from the solution, each known mistake and each correct rewrite
// (or, mixed, every page with 0-4 mistakes; --only: just those hand-ins of it, numbered from 0 as
// `wrongCases` numbers them) with each --jobs (with --baseline, without the diagnosis first), and
// prints seconds per hand-in and per render, the projection for 100 hand-ins and the load average,
// then the confusion table of the diagnosis (benchGrading).
// Exit codes: 0 measured, 1 the grader could not run, 2 bad arguments.
import { parseArgs } from 'node:util';
import { benchGrading, gradingTable, confusionTable, diagnosisCostTable } from '../research/bench/grading.js';
import { CLASS_KINDS } from '../research/bench/grading-class.js';

const USAGE = `usage: npm run bench:grading -- [--handins N (>= 1, default ${CLASS_KINDS.length}: one of each kind)] [--jobs 1,2] [--class kinds|mixed] [--only N,N (mixed)] [--baseline]`;
let values;
try {
  ({ values } = parseArgs({
    options: {
      handins: { type: 'string', default: String(CLASS_KINDS.length) },
      jobs: { type: 'string', default: '1,2' },
      class: { type: 'string', default: 'kinds' },
      only: { type: 'string' },
      baseline: { type: 'boolean', default: false },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`bench-grading: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const count = Number(values.handins);
const jobsList = values.jobs.split(',').map(Number);
const only = values.only ? values.only.split(',').map(Number) : null;
if (
  values.help ||
  !(Number.isInteger(count) && count >= 1) ||
  !jobsList.every((j) => Number.isInteger(j) && j >= 1) ||
  !['kinds', 'mixed'].includes(values.class) ||
  (only && (values.class !== 'mixed' || !only.every((i) => Number.isInteger(i) && i >= 0 && i < count)))
) {
  console.error(
    values.help
      ? USAGE
      : `bench-grading: --handins and each --jobs must be whole numbers >= 1, --only (mixed) hand-in numbers below --handins\n${USAGE}`,
  );
  process.exit(values.help ? 0 : 2);
}

try {
  const { rows, confusion } = await benchGrading({
    count,
    jobsList,
    mixed: values.class === 'mixed',
    only: only && new Set(only),
    baseline: values.baseline,
    onLine: (r) =>
      console.error(
        `--jobs ${r.jobs}: ${r.handins} hand-ins in ${r.seconds.toFixed(1)} s (${r.perHandin.toFixed(2)} s each after ${r.startup.toFixed(1)} s of start-up)`,
      ),
  });
  console.log(gradingTable(rows));
  console.log(`\nWhat the diagnosis costs:\n\n${diagnosisCostTable(rows)}`);
  if (values.class === 'mixed') console.log(`\nDiagnosis of the failing pages (first --jobs run): ${JSON.stringify(confusion)}`);
  else console.log(`\nDiagnosis, each kind of hand-in graded alone (first --jobs run):\n\n${confusionTable(confusion)}`);
} catch (err) {
  console.error(err.message.startsWith('tools/') ? err.message : `bench-grading: ${err.message}`);
  process.exit(1);
}
