#!/usr/bin/env node
// npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout S] [--worksheet CSV] [--lang es|en]
//   [--against [LABEL=]DIR]... [--fresh]
// Grades a class (gradeCommand) and says where the results are; --against compares the hand-ins
// with pages from elsewhere (earlier years, repositories: npm run outside builds one). Cut (Ctrl-C,
// SIGTERM, a closed terminal), it exits at once; run the same command again and it goes on where
// it stopped. Exit codes: 0 graded (whatever the grades), 1 the grader could not run, 2 bad
// arguments, 128 + the signal's number when cut.
import { constants } from 'node:os';
import { parseArgs } from 'node:util';
import { cutNotice, gradeCommand, lastRun, OPTIONS, USAGE, UsageError } from '../course/grade-command.js';

const fail = (message, code) => {
  console.error(`grade: ${message}`);
  process.exit(code);
};
let args;
try {
  args = parseArgs({ allowPositionals: true, options: OPTIONS });
} catch (err) {
  fail(`${err.message}\n${USAGE}`, 2);
}
if (args.values.help) {
  console.error(USAGE);
  process.exit(0);
}
// Cut: exit now (the browsers go with this process); what was finished waits in OUT.partial.
for (const signal of ['SIGINT', 'SIGTERM', 'SIGHUP']) {
  process.once(signal, () => {
    console.error(`\ngrade: ${cutNotice(signal, args.values.out)}`);
    process.exit(128 + constants.signals[signal]);
  });
}
try {
  const lines = await gradeCommand(args, { tty: process.stderr.isTTY, write: (text) => process.stderr.write(text) });
  for (const line of lines) console.log(line);
} catch (err) {
  if (err instanceof UsageError) fail(`${err.message}\n${USAGE}`, 2);
  fail(`${err.message}${lastRun(args.values.out)}`, 1);
}
