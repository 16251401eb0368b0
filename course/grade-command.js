// `npm run grade` (the grade CLI) short of its printing: its options and usage line, the checks
// of its arguments, the class graded (gradeClass) with the progress on the way, and its last
// words, when the class is graded, when the run fails and when it is cut.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { LANGS } from './feedback/i18n.js';
import { progressReporter } from './grade/progress.js';
import { gradeClass } from './run.js';

/** Arguments that cannot grade (the CLI exits 2, with the usage line). */
export class UsageError extends Error {}

export const USAGE =
  'usage: npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout SECONDS] [--worksheet WORKSHEET.csv] [--lang es|en] [--against [LABEL=]DIR|ZIP]... [--fresh]';

/** The options, for node:util's parseArgs. */
export const OPTIONS = {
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

/**
 * gradeClass()'s options from parseArgs()'s { values, positionals } (without onProgress); throws
 * a UsageError when they cannot grade (no hand-ins, --jobs below 1, --timeout not above 0, an
 * unknown --lang, a --worksheet the filled one would overwrite), saying what to give.
 */
export function classOptions({ values: v, positionals }) {
  const [jobs, timeout, out] = [Number(v.jobs), Number(v.timeout), path.resolve(v.out)];
  if (
    positionals.length === 0 ||
    !(Number.isInteger(jobs) && jobs >= 1) ||
    !(timeout > 0) ||
    !LANGS.includes(v.lang) ||
    (v.worksheet && path.resolve(v.worksheet) === path.join(out, 'worksheet.csv'))
  ) {
    throw new UsageError('give hand-in zips or folders, --jobs >= 1, --timeout > 0, --lang es or en, a --worksheet outside --out');
  }
  return {
    inputs: positionals,
    out,
    sceneFiles: v.scenes,
    jobs,
    timeoutMs: timeout * 1000,
    worksheet: v.worksheet ?? null,
    lang: v.lang,
    against: v.against ?? null,
    fresh: v.fresh,
  };
}

/** Where the last finished run is while this one is not (`out` as given), or ''. */
export function lastRun(out) {
  return fs.existsSync(`${path.resolve(out)}.previous`) ? `; the last finished run is in ${out}.previous` : '';
}

/** What the CLI says when cut by `signal` (exiting at once; what was finished waits in OUT.partial). */
export function cutNotice(signal, out) {
  return `cut by ${signal}; ${out} is not written${lastRun(out)}. Run the same command again to go on where it stopped (--fresh starts over)`;
}

/**
 * Grades the class parseArgs()'s `args` name, writing the progress through `write` (one line
 * rewritten in place on a `tty`), and resolves to the lines to print (summaryLines). Throws a
 * UsageError before anything else when the arguments cannot grade.
 */
export async function gradeCommand(args, { tty, write }) {
  const options = classOptions(args);
  const started = Date.now();
  const reporter = progressReporter({ tty, write });
  let result;
  try {
    result = await gradeClass({ ...options, onProgress: (event) => reporter.update(event) });
  } finally {
    if (tty) write('\n'); // the progress line ends
  }
  return summaryLines(result, { seconds: (Date.now() - started) / 1000, perHandin: reporter.secondsPerHandin() });
}

/**
 * The lines the CLI prints once gradeClass() has returned `result` ({ rows, outputs }): how many
 * hand-ins in how long (`seconds`, and `perHandin`, the progress reporter's, or null), and where
 * each output is, relative to the working folder.
 */
function summaryLines({ rows, outputs }, { seconds, perHandin }) {
  const shown = (file) => path.relative(process.cwd(), file) || '.';
  const each = perHandin === null ? '' : ` (${perHandin.toFixed(2)} s per hand-in)`;
  const files = [outputs.grades, outputs.report, outputs.similarity].map(shown).join(', ');
  const lines = [`graded ${rows.length} hand-ins in ${seconds.toFixed(1)} s${each}: ${files}`];
  if (outputs.outside) lines.push(outputs.outside);
  for (const note of outputs.notes) lines.push(`note: ${note}`);
  if (outputs.worksheet) {
    const counts = `${outputs.filled} grades filled, ${outputs.kept} left as they were`;
    lines.push(`worksheet: ${shown(outputs.worksheet)} (${counts}); feedback for Moodle: ${shown(outputs.feedback)}`);
  } else lines.push(`feedback pages: ${shown(outputs.feedback)} (give --worksheet for the zip Moodle uploads)`);
  for (const file of outputs.unmatched) lines.push(`not on the worksheet: ${file}`);
  return lines;
}
