// The grading benchmark (npm run bench:grading, tools/bench-grading.js): a class of hand-ins
// built from the solution and from the rewrites the metric was tuned on (course/grade/variants.js:
// wrong ones and correct ones), graded with each --jobs, timed. It reports seconds per hand-in
// and per render, the start-up (browsers, references) apart from the per-hand-in cost, the
// projection for 100 hand-ins, and the load average, since a busy machine is slower.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { grade, REPO_ROOT } from '../../course/grade/grade.js';
import { DEFAULT_SCENES, loadScenes } from '../../course/grade/scenes.js';
import { readKitPages } from '../../course/kit/pages.js';
import { LESSONS } from '../../js/lessons.js';
import { VARIANTS, applyEdits, readmeFor, zipFiles } from '../../course/grade/variants.js';
import { sampleTreeCpu } from './process-cpu.js';

/** Writes `count` hand-ins into `dir`: the solution, then each variant in turn, over and over. */
export function buildClass(dir, count, root = REPO_ROOT) {
  const { solution } = readKitPages(root);
  const kinds = [{ name: 'solution', page: null, edits: [] }, ...VARIANTS];
  fs.mkdirSync(dir, { recursive: true });
  const made = [];
  for (let i = 0; i < count; i++) {
    const kind = kinds[i % kinds.length];
    const group = 100 + i;
    const pages = Object.fromEntries(LESSONS.map((p) => [p, p === kind.page ? applyEdits(solution[p], kind.edits, `${p}, ${kind.name}`) : solution[p]]));
    const file = path.join(dir, `VID_practica03_Grupo${group}.zip`);
    fs.writeFileSync(file, zipFiles({ ...pages, 'README.md': readmeFor(group) }));
    made.push({ file, kind: kind.name });
  }
  return made;
}

/**
 * Grades `count` hand-ins once per entry of `jobsList`; resolves to rows of { jobs, handins,
 * renders, seconds, startup, perHandin, perRender, workerPerRender, projection100, load:
 * [before, after], cpuSeconds, cpuPerHandin, cpuPerRender, idleProjection100 }. perHandin and
 * perRender are wall-clock seconds after the start-up (the browsers and the references);
 * workerPerRender is what one render costs its worker (perRender times jobs); renders counts
 * every scene drawn, references and the control included. The cpu figures are CPU seconds of the
 * grader and its browsers (process-cpu.js), which the machine's other work does not inflate, and
 * idleProjection100 what 100 hand-ins would take if the machine did nothing else.
 */
export async function benchGrading({ count = 20, jobsList = [1, 2], sceneFiles = [DEFAULT_SCENES], work = os.tmpdir(), onLine = () => {} } = {}) {
  const tmp = fs.mkdtempSync(path.join(work, 'shader-lab-bench-grading-'));
  try {
    const dir = path.join(tmp, 'handins');
    buildClass(dir, count);
    const perScenes = Object.values(loadScenes(sceneFiles).pages).reduce((n, list) => n + list.length, 0);
    const rows = [];
    for (const jobs of jobsList) {
      const load = [os.loadavg()[0]];
      const started = Date.now();
      const cpu = sampleTreeCpu();
      let startup = null;
      let cpuStartup = null;
      const result = await grade({
        inputs: [dir], out: path.join(tmp, `out-${jobs}`), sceneFiles, jobs, workRoot: tmp,
        onProgress: ({ done }) => {
          if (done === 0) [startup, cpuStartup] = [(Date.now() - started) / 1000, cpu.read()];
        },
      });
      const seconds = (Date.now() - started) / 1000;
      const cpuSeconds = cpu.stop();
      const cpuPerHandin = (cpuSeconds - cpuStartup) / count;
      load.push(os.loadavg()[0]);
      const perHandin = (seconds - startup) / count;
      // Renders after the start-up: the hand-ins' and the control's (the references are start-up).
      const perRender = (seconds - startup) / (result.renders - perScenes);
      const row = {
        jobs, handins: count, renders: result.renders, seconds, startup, perHandin, perRender, workerPerRender: perRender * jobs,
        projection100: startup + 100 * perHandin, cpuSeconds, cpuPerHandin, cpuPerRender: (cpuSeconds - cpuStartup) / (result.renders - perScenes),
        // On an idle machine with `jobs` cores the CPU time would be the wall time, shared out.
        idleProjection100: (cpuStartup + 100 * cpuPerHandin) / Math.min(jobs, os.availableParallelism()), load,
      };
      rows.push(row);
      onLine(row);
    }
    return rows;
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

/** The results as a Markdown table (course/grade/README.md, "Time limit and parallel renders"). */
export function gradingTable(rows) {
  const f = (x, d = 1) => x.toFixed(d);
  return [
    '| --jobs | hand-ins | renders | total s | start-up s | s per hand-in | s per render (wall) | s per render (worker) | projected for 100 | CPU s per hand-in | CPU s per render | 100 on an idle machine | load average (1 min) before → after |',
    '|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|',
    ...rows.map((r) => `| ${r.jobs} | ${r.handins} | ${r.renders} | ${f(r.seconds)} | ${f(r.startup)} | ${f(r.perHandin, 2)} | ${f(r.perRender, 3)} | ${f(r.workerPerRender, 3)} | ${f(r.projection100, 0)} s | ${f(r.cpuPerHandin, 2)} | ${f(r.cpuPerRender, 3)} | ${f(r.idleProjection100, 0)} s | ${f(r.load[0])} → ${f(r.load[1])} |`),
  ].join('\n');
}
