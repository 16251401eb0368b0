// A grading run cut and started again (npm run bench:cut; the grader's README,
// "A run cut short"): `npm run grade` on a class, uncut and timed; then, for each signal and each
// point of the cut, the same command over a folder holding a previous run, cut there, checked (no
// process of the run left a few seconds later, the output folder not showing the previous run),
// started again, timed and compared byte for byte with the uncut run. Then a hand-in changed
// between a cut and its resume, and --fresh.
import fs from 'node:fs';
import path from 'node:path';
import { runGrade } from './grade-run.js';

/** The files a grading publishes that must not depend on how often it was cut. */
export function outputsOf(out) {
  const files = ['grades.csv', 'report.html', 'similarity.html'];
  const feedback = path.join(out, 'feedback');
  if (fs.existsSync(feedback)) files.push(...fs.readdirSync(feedback).map((f) => path.join('feedback', f)));
  return Object.fromEntries(files.map((f) => [f, fs.existsSync(path.join(out, f)) ? fs.readFileSync(path.join(out, f)) : null]));
}

/** The names of the outputs of `a` and `b` that differ (or exist in one only). */
export function differing(a, b) {
  const names = new Set([...Object.keys(a), ...Object.keys(b)]);
  return [...names].filter((n) => !(a[n] && b[n] && a[n].equals(b[n])));
}

/** The cuts measured: { signal, at (share of the class finished), change, fresh }. */
export const CUTS = [
  ...['SIGINT', 'SIGKILL'].flatMap((signal) => [1 / 3, 2 / 3].map((at) => ({ signal, at }))),
  { signal: 'SIGKILL', at: 1 / 3, change: true },
  { signal: 'SIGKILL', at: 1 / 3, fresh: true },
];

/**
 * benchCut({ count, jobs, scenes, work, onLine }) -> rows: a class of `count` (buildClass) graded
 * uncut, then for each of SIGINT and SIGKILL at about a third and two thirds: cut over a folder
 * holding the uncut run (as last week's), checked, started again, compared; then one cut with a
 * finished hand-in changed before the resume, and one resumed with --fresh. Each row: { name,
 * seconds (the run started again), share (of the uncut run's time), reused, drawingsReused, left, previousShown,
 * differ (the outputs not as uncut; both sides kept in the folder `kept`),
 * identical, code }. `cases`: CUTS, or some of them.
 */
export async function benchCut({ count = 30, jobs = 2, scenes = null, cases = CUTS, work, onLine = () => {} }) {
  const { buildClass } = await import('./grading-class.js');
  const tmp = fs.mkdtempSync(path.join(work, 'shader-lab-bench-cut-'));
  const args = (out, extra = []) => ['in', '--out', out, '--jobs', String(jobs), ...(scenes ? ['--scenes', scenes] : []), ...extra];
  try {
    const made = buildClass(path.join(tmp, 'in'), count);
    const uncut = await runGrade(args('uncut'), { cwd: tmp });
    if (uncut.code !== 0) throw new Error(`bench-cut: the uncut run failed: ${uncut.stderr.slice(-500)}`);
    const expected = outputsOf(path.join(tmp, 'uncut'));
    const rows = [
      {
        name: 'uncut',
        seconds: uncut.seconds,
        share: 1,
        cpu: uncut.cpu,
        cpuShare: 1,
        reused: 0,
        drawingsReused: 0,
        left: [],
        previousShown: false,
        identical: true,
        code: 0,
      },
    ];
    onLine(rows[0]);
    for (const c of cases) {
      const out = path.join(tmp, 'cut');
      for (const d of [out, `${out}.partial`, `${out}.previous`]) fs.rmSync(d, { recursive: true, force: true });
      fs.cpSync(path.join(tmp, 'uncut'), out, { recursive: true });
      const done = Math.round(count * c.at);
      const cut = await runGrade(args('cut'), { cwd: tmp, cut: { done, signal: c.signal } });
      // The folder as an instructor finds it after the cut: last week's grades must not be in --out.
      const previousShown = fs.existsSync(path.join(out, 'grades.csv'));
      const original = fs.readFileSync(made[0].file);
      // A finished hand-in changed before the resume: the first (the solution) now holds the
      // second's pages (a known mistake), so its row must read as the second's.
      if (c.change) fs.writeFileSync(made[0].file, fs.readFileSync(made[1].file));
      const resumed = await runGrade(args('cut', c.fresh ? ['--fresh'] : []), { cwd: tmp });
      fs.writeFileSync(made[0].file, original);
      const got = outputsOf(out);
      const differ = c.change ? (changedRowsRight(expected, got) ? [] : ['grades.csv']) : differing(expected, got);
      const identical = differ.length === 0;
      const row = {
        name: `${c.signal} at ${done}/${count}${c.change ? ', two finished hand-ins swapped' : ''}${c.fresh ? ', --fresh' : ''}`,
        seconds: resumed.seconds,
        share: resumed.seconds / uncut.seconds,
        cpu: resumed.cpu,
        cpuShare: resumed.cpu / uncut.cpu,
        reused: resumed.reused,
        drawingsReused: resumed.drawingsReused,
        left: cut.left,
        previousShown,
        identical,
        differ,
        code: resumed.code,
      };
      if (!identical) row.kept = keepDiffering(work, differ, { uncut: expected, cut: got });
      rows.push(row);
      onLine(row);
    }
    return rows;
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

// The outputs that differ from the uncut run's, both sides, kept in a folder of `work` for a look.
function keepDiffering(work, names, sides) {
  const keep = fs.mkdtempSync(path.join(work, 'shader-lab-bench-cut-differ-'));
  for (const name of names)
    for (const [side, files] of Object.entries(sides)) {
      if (!files[name]) continue;
      fs.mkdirSync(path.dirname(path.join(keep, side, name)), { recursive: true });
      fs.writeFileSync(path.join(keep, side, name), files[name]);
    }
  return keep;
}

// grades.csv after the first hand-in took the second's pages: its scores are the second's, every other row as uncut.
function changedRowsRight(expected, got) {
  const rows = (bytes) => bytes?.toString().trim().split('\n') ?? [];
  const [want, have] = [rows(expected['grades.csv']), rows(got['grades.csv'])];
  const scores = (row) => row.split(',').slice(2, 6).join(',');
  return want.length === have.length && scores(have[1]) === scores(want[2]) && have.every((row, i) => i === 1 || row === want[i]);
}

/** The rows as a Markdown table. */
export function cutTable(rows) {
  const lines = [
    '| run | started again in | of the uncut time | CPU s | of the uncut CPU | reused | catalogue drawings reused | processes left 5 s after the cut | previous run in --out | outputs as uncut |',
    '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | --- |',
  ];
  for (const r of rows)
    lines.push(
      `| ${r.name} | ${r.seconds.toFixed(1)} s | ${(100 * r.share).toFixed(0)} % | ${r.cpu.toFixed(1)} | ${(100 * r.cpuShare).toFixed(0)} % | ${r.reused} | ${r.drawingsReused} | ${r.left.length} | ${r.previousShown ? 'yes' : 'no'} | ${r.identical ? 'yes' : `NO (${r.differ.join(', ')})`} |`,
    );
  return lines.join('\n');
}
