#!/usr/bin/env node
// npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout S] [--worksheet CSV] [--lang es|en] [--against [LABEL=]DIR]...
// With --worksheet, or a zip that may hold several hand-ins among HANDINS (Moodle's "Download all
// submissions", or one cut short), through the Moodle adapter (course/moodle/roundtrip.js); else
// straight to the grader. With --against, folders or zips of pages from elsewhere (earlier years,
// repositories: npm run outside builds one), read before any render, each hand-in compared with
// them for similarity.html and report.html (matchOutside); no grade depends on it.
// Exit codes: 0 graded (whatever the grades), 1 the grader could not run, 2 bad arguments.
import os from 'node:os';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { LANGS } from '../course/feedback/i18n.js';
import { DEFAULT_SCENES } from '../course/grade/scenes.js';
import { progressReporter } from '../course/grade/progress.js';

const USAGE =
  'usage: npm run grade -- HANDINS... [--out DIR] [--scenes FILE]... [--jobs N] [--timeout SECONDS] [--worksheet WORKSHEET.csv] [--lang es|en] [--against [LABEL=]DIR|ZIP]...';
const OPTIONS = {
  out: { type: 'string', default: 'grading' },
  scenes: { type: 'string', multiple: true },
  jobs: { type: 'string', default: String(os.availableParallelism()) },
  timeout: { type: 'string', default: '30' },
  worksheet: { type: 'string' },
  lang: { type: 'string', default: 'es' },
  against: { type: 'string', multiple: true },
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
const started = Date.now();
const reporter = progressReporter({ tty: process.stderr.isTTY, write: (text) => process.stderr.write(text) });
const options = {
  out,
  sceneFiles: v.scenes ?? [DEFAULT_SCENES],
  jobs,
  timeoutMs: timeout * 1000,
  onProgress: (event) => reporter.update(event),
};
try {
  // Loaded once the arguments are good: the grader brings in puppeteer, which a usage message does not need.
  const [{ grade, REPO_ROOT }, { openInputs }, { writeSimilarity }, { writeFeedbackPages }, { outsideSummary }] = await Promise.all(
    [
      '../course/grade/grade.js',
      '../course/grade/handins.js',
      '../course/similarity/write.js',
      '../course/feedback/write.js',
      '../course/similarity/outside-html.js',
    ].map((m) => import(m)),
  );
  // Read before the renders, so a wrong folder fails in a second; loaded only then, as it reads
  // earlier years' Moodle downloads (the Moodle adapter stays unloaded without Moodle input).
  if (v.against) {
    const { readOutside, parseAgainst } = await import('../course/similarity/outside-corpus.js');
    options.against = await readOutside(v.against.map(parseAgainst));
  }
  const opened = v.worksheet ? null : await openInputs(positionals, REPO_ROOT);
  let rows;
  let moodle;
  let outside;
  // A refused zip may be a download cut short: the adapter then stops (course/moodle/damaged.js).
  const damaged = opened?.handins.some((h) => h.rejected) ? (await import('../course/moodle/damaged.js')).damagedDownload : () => null;
  if (v.worksheet || opened.handins.some((h) => h.bundle || (h.rejected && damaged(h.file, h.rejected)))) {
    const { gradeForMoodle } = await import('../course/moodle/roundtrip.js');
    ({ rows, moodle, outside } = await gradeForMoodle({
      inputs: positionals,
      opened,
      worksheet: v.worksheet ?? null,
      lang: v.lang,
      ...options,
    }));
  } else {
    const result = await grade({ opened, ...options });
    const name = (g) => path.basename(g.file);
    ({ rows, outside } = result);
    moodle = {
      similarity: writeSimilarity({ out, graded: result.graded, kit: result.kit, label: name, outside }),
      feedback: writeFeedbackPages({ dir: path.join(out, 'feedback'), graded: result.graded, lang: v.lang, people: (g) => [name(g)] }),
      notes: [],
      unmatched: [],
    };
  }
  if (process.stderr.isTTY) process.stderr.write('\n');
  const each = reporter.secondsPerHandin();
  console.log(
    `graded ${rows.length} hand-ins in ${((Date.now() - started) / 1000).toFixed(1)} s${each === null ? '' : ` (${each.toFixed(2)} s per hand-in)`}: ${v.out}/grades.csv, ${v.out}/report.html, ${moodle.similarity}`,
  );
  if (outside) console.log(outsideSummary(outside));
  for (const note of moodle.notes) console.log(`note: ${note}`);
  if (moodle.worksheet)
    console.log(
      `worksheet: ${moodle.worksheet} (${moodle.filled} grades filled, ${moodle.kept} left as they were); feedback for Moodle: ${moodle.feedback}`,
    );
  else console.log(`feedback pages: ${moodle.feedback} (give --worksheet for the zip Moodle uploads)`);
  for (const file of moodle.unmatched) console.log(`not on the worksheet: ${file}`);
} catch (err) {
  if (process.stderr.isTTY) process.stderr.write('\n');
  fail(err.message, 1);
}
