#!/usr/bin/env node
// npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout S] [--worksheet CSV] [--lang es|en]
//   [--against [LABEL=]DIR]... [--fresh]
// Grades a class (gradeClass) and says where the results are; --against compares the hand-ins
// with pages from elsewhere (earlier years, repositories: npm run outside builds one). Cut (Ctrl-C, SIGTERM, a closed
// terminal), it exits at once; run the same command again and it goes on where it stopped.
// Exit codes: 0 graded (whatever the grades), 1 the grader could not run, 2 bad arguments,
// 128 + the signal's number when cut.
import fs from 'node:fs';
import os, { constants } from 'node:os';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { gradeClass, LANGS, progressReporter } from '../course/run.js';

const USAGE =
  'usage: npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout SECONDS] [--worksheet WORKSHEET.csv] [--lang es|en] [--against [LABEL=]DIR|ZIP]... [--fresh]';
const OPTIONS = {
  out: { type: 'string', default: 'grading' },
  scenes: { type: 'string', multiple: true },
  jobs: { type: 'string', default: String(os.availableParallelism()) },
  timeout: { type: 'string', default: '30' },
  worksheet: { type: 'string' },
  lang: { type: 'string', default: 'es' },
  against: { type: 'string', multiple: true },
  fresh: { type: 'boolean', default: false },
  help: { type: 'boolean', short: 'h' },
};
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
const { values: v, positionals } = args;
const [jobs, timeout, out] = [Number(v.jobs), Number(v.timeout), path.resolve(v.out)];
if (v.help) {
  console.error(USAGE);
  process.exit(0);
}
if (
  positionals.length === 0 ||
  !(Number.isInteger(jobs) && jobs >= 1) ||
  !(timeout > 0) ||
  !LANGS.includes(v.lang) ||
  (v.worksheet && path.resolve(v.worksheet) === path.join(out, 'worksheet.csv'))
) {
  fail(`give hand-in zips or folders, --jobs >= 1, --timeout > 0, --lang es or en, a --worksheet outside --out\n${USAGE}`, 2);
}
// Where the last finished run is while this one is not.
const previous = () => (fs.existsSync(`${out}.previous`) ? `; the last finished run is in ${v.out}.previous` : '');
// Cut: exit now (the browsers go with this process); what was finished waits in OUT.partial.
for (const signal of ['SIGINT', 'SIGTERM', 'SIGHUP']) {
  process.once(signal, () => {
    console.error(
      `\ngrade: cut by ${signal}; ${v.out} is not written${previous()}. Run the same command again to go on where it stopped (--fresh starts over)`,
    );
    process.exit(128 + constants.signals[signal]);
  });
}
const started = Date.now();
const reporter = progressReporter({ tty: process.stderr.isTTY, write: (text) => process.stderr.write(text) });
try {
  const { rows, outputs, diagnosis } = await gradeClass({
    inputs: positionals,
    out,
    sceneFiles: v.scenes,
    jobs,
    timeoutMs: timeout * 1000,
    worksheet: v.worksheet ?? null,
    lang: v.lang,
    against: v.against ?? null,
    fresh: v.fresh,
    onProgress: (event) => reporter.update(event),
  });
  if (process.stderr.isTTY) process.stderr.write('\n');
  const each = reporter.secondsPerHandin();
  const shown = (file) => path.relative(process.cwd(), file) || '.';
  console.log(
    `graded ${rows.length} hand-ins in ${((Date.now() - started) / 1000).toFixed(1)} s${each === null ? '' : ` (${each.toFixed(2)} s per hand-in)`}: ${[outputs.grades, outputs.report, outputs.similarity].map(shown).join(', ')}`,
  );
  if (diagnosis?.recorded) console.log(`the catalogue of mistakes: ${diagnosis.recorded} drawings reused from the run cut before`);
  if (outputs.outside) console.log(outputs.outside);
  for (const note of outputs.notes) console.log(`note: ${note}`);
  if (outputs.worksheet)
    console.log(
      `worksheet: ${shown(outputs.worksheet)} (${outputs.filled} grades filled, ${outputs.kept} left as they were); feedback for Moodle: ${shown(outputs.feedback)}`,
    );
  else console.log(`feedback pages: ${shown(outputs.feedback)} (give --worksheet for the zip Moodle uploads)`);
  for (const file of outputs.unmatched) console.log(`not on the worksheet: ${file}`);
} catch (err) {
  if (process.stderr.isTTY) process.stderr.write('\n');
  fail(`${err.message}${previous()}`, 1);
}
