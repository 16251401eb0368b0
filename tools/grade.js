#!/usr/bin/env node
// npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout S] [--worksheet CSV] [--lang es|en]
// HANDINS may include Moodle's "Download all submissions" zip (course/moodle/roundtrip.js).
// Exit codes: 0 graded (whatever the grades), 1 the grader could not run, 2 bad arguments.
import os from 'node:os';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { LANGS } from '../course/moodle/i18n.js';
import { DEFAULT_SCENES } from '../course/grade/scenes.js';
import { progressReporter } from '../course/grade/progress.js';

const USAGE = 'usage: npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout SECONDS] [--worksheet WORKSHEET.csv] [--lang es|en]';

let args;
try {
  args = parseArgs({
    allowPositionals: true,
    options: {
      out: { type: 'string', default: 'grading' },
      scenes: { type: 'string', multiple: true },
      jobs: { type: 'string', default: String(os.availableParallelism()) },
      timeout: { type: 'string', default: '30' },
      worksheet: { type: 'string' },
      lang: { type: 'string', default: 'es' },
      help: { type: 'boolean', short: 'h' },
    },
  });
} catch (err) {
  console.error(`tools/grade.js: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const { values, positionals } = args;
const jobs = Number(values.jobs);
const timeout = Number(values.timeout);
const sameFile = values.worksheet && path.resolve(values.worksheet) === path.resolve(values.out, 'worksheet.csv');
if (values.help || positionals.length === 0 || !(Number.isInteger(jobs) && jobs >= 1) || !(timeout > 0) || !LANGS.includes(values.lang) || sameFile) {
  console.error(values.help ? USAGE : `tools/grade.js: give hand-in zips or folders, --jobs >= 1, --timeout > 0, --lang es or en, a --worksheet outside --out\n${USAGE}`);
  process.exit(values.help ? 0 : 2);
}

const tty = process.stderr.isTTY;
const started = Date.now();
const reporter = progressReporter({ tty, write: (text) => process.stderr.write(text) });
const progress = (event) => reporter.update(event);

try {
  // Loaded once the arguments are good: the grader brings in Playwright (about a second), which a
  // usage message does not need.
  const { gradeForMoodle } = await import('../course/moodle/roundtrip.js');
  const { rows, moodle } = await gradeForMoodle({ inputs: positionals, out: values.out, worksheet: values.worksheet ?? null, lang: values.lang, sceneFiles: values.scenes ?? [DEFAULT_SCENES], jobs, timeoutMs: timeout * 1000, onProgress: progress });
  if (tty) process.stderr.write('\n');
  const each = reporter.secondsPerHandin();
  console.log(`graded ${rows.length} hand-ins in ${((Date.now() - started) / 1000).toFixed(1)} s${each === null ? '' : ` (${each.toFixed(2)} s per hand-in)`}: ${values.out}/grades.csv, ${values.out}/report.html, ${moodle.similarity}`);
  for (const note of moodle.notes) console.log(`note: ${note}`);
  if (moodle.worksheet) console.log(`worksheet: ${moodle.worksheet} (${moodle.filled} grades filled, ${moodle.kept} left as they were); feedback for Moodle: ${moodle.feedback}`);
  else console.log(`feedback pages: ${moodle.feedback} (give --worksheet for the zip Moodle uploads)`);
  for (const file of moodle.unmatched) console.log(`not on the worksheet: ${file}`);
} catch (err) {
  if (tty) process.stderr.write('\n');
  console.error(err.message.startsWith('tools/') ? err.message : `tools/grade.js: ${err.message}`);
  process.exit(1);
}
