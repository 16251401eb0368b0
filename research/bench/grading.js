// The grading benchmark (npm run bench:grading): a class of hand-ins
// built from the solution, each known mistake alone (the catalogue) and each correct rewrite
// (CORRECT_REWRITES), graded with each --jobs, timed. It reports seconds per hand-in
// and per render, the start-up (browsers, references, the catalogue) apart from the per-hand-in
// cost, the projection for 100 hand-ins, and the load average, since a busy machine is slower;
// and the confusion table of the diagnosis: what each hand-in's pages were named as.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { grade, REPO_ROOT } from '../../course/grade/grade.js';
import { DEFAULT_SCENES, loadScenes } from '../../course/grade/scenes.js';
import { LESSONS } from '../../lesson/pages.js';
import { sampleTreeCpu } from './process-cpu.js';
import { buildMixedClass, mixedConfusion } from './mixed-class.js';
import { CLASS_KINDS, buildClass } from './grading-class.js';

/**
 * Grades `count` hand-ins once per entry of `jobsList`; resolves to rows of { jobs, handins,
 * renders, seconds, startup, perHandin, perRender, workerPerRender, projection100, load:
 * [before, after], cpuSeconds, cpuPerHandin, cpuPerRender, idleProjection100 }. perHandin and
 * perRender are wall-clock seconds after the start-up (the browsers and the references);
 * workerPerRender is what one render costs its worker (perRender times jobs); renders counts
 * every scene drawn, references and the control included. The cpu figures are CPU seconds of the
 * grader and its browsers (sampleTreeCpu), which the machine's other work does not inflate, and
 * idleProjection100 what 100 hand-ins would take if the machine did nothing else. `only` (with
 * `mixed`): the numbers of the class's hand-ins to grade, the others left out (buildMixedClass).
 */
export async function benchGrading({
  count = CLASS_KINDS.length,
  jobsList = [1, 2],
  sceneFiles = [DEFAULT_SCENES],
  work = os.tmpdir(),
  mixed = false,
  only = null,
  baseline = false,
  onLine = () => {},
} = {}) {
  const tmp = fs.mkdtempSync(path.join(work, 'shader-lab-bench-grading-'));
  try {
    const dir = path.join(tmp, 'handins');
    const made = mixed ? buildMixedClass(dir, count, REPO_ROOT, undefined, only) : buildClass(dir, count);
    let confusion = null;
    const perScenes = Object.values(loadScenes(sceneFiles).pages).reduce((n, list) => n + list.length, 0);
    const rows = [];
    // With `baseline`, each --jobs grades the class without the diagnosis first, in the same run.
    const runs = jobsList.flatMap((jobs) => (baseline ? [false, true] : [true]).map((diagnose) => ({ jobs, diagnose })));
    for (const { jobs, diagnose } of runs) {
      const load = [os.loadavg()[0]];
      const started = Date.now();
      const cpu = sampleTreeCpu();
      let startup = null;
      let cpuStartup = null;
      const result = await grade({
        inputs: [dir],
        out: path.join(tmp, `out-${jobs}`),
        sceneFiles,
        jobs,
        workRoot: tmp,
        diagnose,
        onProgress: ({ done }) => {
          if (done === 0) [startup, cpuStartup] = [(Date.now() - started) / 1000, cpu.read()];
        },
      });
      const seconds = (Date.now() - started) / 1000;
      const cpuSeconds = cpu.stop();
      const cpuPerHandin = (cpuSeconds - cpuStartup) / made.length;
      load.push(os.loadavg()[0]);
      const perHandin = (seconds - startup) / made.length;
      // Renders after the start-up: the hand-ins' and the control's (the references are start-up).
      // The catalogue's entries and sets are drawn with the hand-ins, when a page first fails.
      const afterStartup = result.renders - perScenes - (result.diagnosis?.entryRenders ?? 0);
      const perRender = (seconds - startup) / afterStartup;
      const row = {
        jobs,
        handins: made.length,
        renders: result.renders,
        seconds,
        startup,
        perHandin,
        perRender,
        workerPerRender: perRender * jobs,
        projection100: startup + 100 * perHandin,
        cpuSeconds,
        cpuPerHandin,
        cpuPerRender: (cpuSeconds - cpuStartup) / afterStartup,
        // On an idle machine with `jobs` cores the CPU time would be the wall time, shared out.
        idleProjection100: (cpuStartup + 100 * cpuPerHandin) / Math.min(jobs, os.availableParallelism()),
        load,
        setsDrawn: result.diagnosis?.sets ?? 0,
        catalogueSeconds: result.diagnosis?.renderSeconds ?? 0,
        waitSeconds: result.diagnosis?.waitSeconds ?? 0,
        diagnose,
        ...diagnosisCost(result),
      };
      if (diagnose) confusion ??= mixed ? mixedConfusion(made, result.graded) : confusionOf(made, result.graded);
      rows.push(row);
      onLine(row);
    }
    return { rows, confusion };
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

// The failing pages that compile (the ones the diagnosis explains) and what it drew for them:
// the catalogue's entries (once per run), the sets and the pages drawn again opaque.
function diagnosisCost({ graded, diagnosis }) {
  const failingPages = graded
    .flatMap((g) => Object.values(g.pages ?? {}))
    .filter((r) => !r.compileErrors?.length && r.scenes?.some((s) => !s.pass && s.offShare !== null)).length;
  const d = diagnosis ?? { entryRenders: 0, setRenders: 0, opaqueRenders: 0 };
  return { failingPages, entryRenders: d.entryRenders, searchRenders: d.setRenders + (d.opaqueRenders ?? 0) };
}

const named = (page) => (page?.diagnosis?.matches ?? []).map((m) => m.map((x) => x.id).join(' + '));

/**
 * One row per kind of hand-in (its first in the class): { kind, page, expected, score, failing,
 * named (on its page), elsewhere (names given to its other pages), right }. Right: a mistake is
 * named as itself (alone, or beside an entry drawing the same images), a correct page as nothing,
 * and every other page of the hand-in as nothing.
 */
export function confusionOf(made, graded) {
  const rows = [];
  for (const kind of CLASS_KINDS) {
    const i = made.findIndex((m) => m.kind === kind);
    if (i < 0) continue;
    const g = graded[i];
    const page = kind.page ?? LESSONS[0];
    const mine = g.pages[page];
    const elsewhere = LESSONS.filter((p) => p !== page).flatMap((p) => named(g.pages[p]).map((n) => `${p}: ${n}`));
    const names = named(mine);
    const right =
      elsewhere.length === 0 &&
      (kind.mistake ? names.includes(kind.mistake) && names.every((n) => !n.includes(' + ')) : mine.diagnosis === null);
    rows.push({
      kind: kind.name,
      page,
      expected: kind.mistake ?? 'nothing',
      score: mine.score,
      failing: mine.scenes.filter((s) => !s.pass).map((s) => s.name),
      named: names,
      elsewhere,
      right,
    });
  }
  return rows;
}

/** The confusion table as Markdown (the grader's README, "Diagnosis"). */
export function confusionTable(rows) {
  return [
    '| hand-in | page | score | failing public scenes | named as | other pages named | right |',
    '|---|---|---:|---|---|---|---|',
    ...rows.map(
      (r) =>
        `| ${r.kind} | ${r.page} | ${r.score} | ${r.failing.join(', ') || '—'} | ${r.named.join(' or ') || 'nothing'} | ${r.elsewhere.join('; ') || '—'} | ${r.right ? 'yes' : '**no**'} |`,
    ),
    '',
    `${rows.filter((r) => r.right).length} of ${rows.length} named right.`,
  ].join('\n');
}

/** The results as a Markdown table (the grader's README, "Time limit and parallel renders"). */
export function gradingTable(rows) {
  const f = (x, d = 1) => x.toFixed(d);
  return [
    '| --jobs | hand-ins | renders | sets drawn | total s | start-up s (catalogue) | s per hand-in | s per render (wall) | s per render (worker) | projected for 100 | CPU s per hand-in | CPU s per render | 100 on an idle machine | load average (1 min) before → after |',
    '|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|',
    ...rows.map(
      (r) =>
        `| ${r.jobs} | ${r.handins} | ${r.renders} | ${r.setsDrawn} | ${f(r.seconds)} | ${f(r.startup)} (${f(r.catalogueSeconds)}) | ${f(r.perHandin, 2)} | ${f(r.perRender, 3)} | ${f(r.workerPerRender, 3)} | ${f(r.projection100, 0)} s | ${f(r.cpuPerHandin, 2)} | ${f(r.cpuPerRender, 3)} | ${f(r.idleProjection100, 0)} s | ${f(r.load[0])} → ${f(r.load[1])} |`,
    ),
  ].join('\n');
}

/**
 * What the diagnosis costs, each run beside the one without it (`baseline`): failing pages, the
 * catalogue's renders, the search's renders per failing page, CPU seconds and their ratio.
 */
export function diagnosisCostTable(rows) {
  const f = (x, d = 1) => x.toFixed(d);
  const base = (r) => rows.find((b) => b.jobs === r.jobs && !b.diagnose);
  return [
    '| --jobs | diagnosis | failing pages | catalogue renders | search renders per failing page | a worker waiting for the other s | total s | CPU s | CPU of the run without | 100 on an idle machine | load average before → after |',
    '|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|',
    ...rows.map((r) => {
      const b = base(r);
      const perPage = r.failingPages ? f(r.searchRenders / r.failingPages, 1) : '—';
      return `| ${r.jobs} | ${r.diagnose ? 'on' : 'off'} | ${r.failingPages} | ${r.entryRenders} | ${r.diagnose ? perPage : '—'} | ${r.diagnose ? f(r.waitSeconds) : '—'} | ${f(r.seconds)} | ${f(r.cpuSeconds)} | ${b && r.diagnose ? `${f(r.cpuSeconds / b.cpuSeconds, 2)}×` : '—'} | ${f(r.idleProjection100, 0)} s | ${f(r.load[0])} → ${f(r.load[1])} |`;
    }),
  ].join('\n');
}
