// The grader (README "Grading"): hand-ins in, grades.csv + report.html + images out.
// References are rendered first from the solution pages; then each hand-in's pages, several
// hand-ins at a time, one per render worker (course/grade/render.js: a browser each, one warm
// page per lesson); last the control, the solution's pages graded as one more hand-in through
// the same path, which must score 100 on every scene or no grades are written.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync, strToU8 } from 'fflate';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { onlyShadersDiffer } from '../kit/pages.js';
import { loadScenes, DEFAULT_SCENES } from './scenes.js';
import { openHandin, openInputs, studentSources } from './handins.js';
import { startGradeServer } from './server.js';
import { createWorkers, lessonUrl, runWorkers } from './render.js';
import { renderReferences } from './references.js';
import { gradePage } from './page-grade.js';
import { totalScore, gradesCsv } from './score.js';
import { reasonOf } from './reason.js';
import { createDiagnosis } from './diagnosis.js';
import { reportHtml } from './report.js';
import { outsideMatches } from '../similarity/write.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const RENDER_TIMEOUT_MS = 30_000;
const CONTROL_ID = 'control';

/**
 * One opened hand-in (course/grade/handins.js), start to end, on `worker`; never throws (a crash
 * becomes the row's reason). `sources`, the student's shaders, are kept for course/similarity/.
 */
async function gradeHandin(ctx, worker, handin, id) {
  const relative = path.relative(process.cwd(), handin.file);
  const display = relative && !relative.startsWith('..') ? relative : handin.file;
  const graded = { id, file: display, group: null, rejected: '', warnings: [], readme: null, pages: {}, total: 0, reason: '' };
  try {
    if (handin.crashed) throw new Error(handin.crashed);
    Object.assign(graded, { group: handin.group, rejected: handin.rejected, warnings: handin.warnings, readme: handin.readme });
    if (handin.rejected) return graded;
    graded.sources = studentSources(handin);
    const dir = path.join(ctx.work, id);
    fs.mkdirSync(dir, { recursive: true });
    for (const page of ctx.lessons) {
      const prepared = handin.pages[page];
      // The composed page is loaded only where the kit page has no lab.setShaders (render.js).
      const composedFile = path.join(dir, page);
      if (prepared.composed) fs.writeFileSync(composedFile, prepared.composed);
      graded.pages[page] = await gradePage({
        worker,
        page,
        prepared,
        composedFile,
        id,
        out: ctx.out,
        kitUrl: lessonUrl(`${ctx.server.url}/${ctx.mounts[page]}`, page, ctx.scenes.size),
        scenes: ctx.scenes.pages[lessonKey(page)],
        references: ctx.references[page],
        diagnose: ctx.diagnosis && (({ scenes, images }) => ctx.diagnosis.diagnose({ page, scenes, images, worker })),
      });
    }
    graded.total = totalScore(Object.fromEntries(Object.entries(graded.pages).map(([p, r]) => [p, r.score])));
  } catch (err) {
    graded.rejected = `grader crashed: ${err.message.split('\n')[0]}`;
    graded.total = 0;
  }
  return graded;
}

/** The control hand-in: the solution pages, zipped as a student's would be. */
function writeControl(work, solution, lessons) {
  const file = path.join(work, 'VID_practica03_Grupo00.zip');
  fs.writeFileSync(file, zipSync(Object.fromEntries(lessons.map((p) => [p, strToU8(solution[p])]))));
  return file;
}

/** Throws unless the control passed every scene: then a grade would say more about the grader. */
function checkControl(control, lessons) {
  const failed = control.rejected
    ? [control.rejected]
    : lessons.flatMap((page) => (control.pages[page]?.scenes ?? []).filter((s) => !s.pass).map((s) => `${page} ${s.name}: ${s.result}`));
  if (failed.length) {
    throw new Error(
      `grade: the control (the solution's own pages graded as a hand-in) fails ${failed.join('; ')}; ` +
        'no grades written. A timeout means the machine was too busy (grade again, or raise --timeout); anything else is a grader bug',
    );
  }
}

/**
 * grade({ inputs | opened, out, sceneFiles, jobs, timeoutMs, root, onProgress, launch, workRoot, diagnose, against })
 * -> { rows, graded, control, restarts, renders, seconds, kit, diagnosis, outside }. `opened` is openInputs()'s
 * { pages, handins } when the caller opened them (course/moodle/ does, to unpack bulk downloads
 * first); else `inputs` are opened here. Writes out/grades.csv, out/report.html
 * and out/images/; uses a temporary folder inside workRoot (default: the system's) for the
 * composed pages, and removes it. `timeoutMs` bounds a step that runs a student's shaders
 * (course/grade/render.js gives retries and pristine pages RETRY_FACTOR times as much).
 * onProgress({ done, total, file, total100, elapsedMs }) after the references and each hand-in.
 * `diagnose` (default true): name the known mistake a failing page matches (course/grade/diagnosis.js;
 * `diagnosis` returns what it drew); no grade depends on it.
 * `against`: pages from elsewhere (the similarity room's readOutside()'s), or null;
 * the hand-ins are compared with them once graded, for report.html and `outside` (no grade,
 * reason or feedback depends on it).
 */
export async function grade({
  inputs,
  opened,
  out = 'grading',
  sceneFiles = [DEFAULT_SCENES],
  jobs = os.availableParallelism(),
  timeoutMs = RENDER_TIMEOUT_MS,
  root = REPO_ROOT,
  onProgress = () => {},
  launch,
  workRoot = os.tmpdir(),
  diagnose = true,
  against = null,
}) {
  const started = Date.now();
  const scenes = loadScenes(sceneFiles);
  const {
    pages: { kit, solution },
    handins,
  } = opened ?? (await openInputs(inputs, root));
  const lessons = LESSONS.filter((p) => scenes.pages[lessonKey(p)]?.length);
  out = path.resolve(out);
  fs.mkdirSync(out, { recursive: true });
  const work = fs.mkdtempSync(path.join(workRoot, 'shader-lab-grade-'));
  const server = await startGradeServer({ root });
  const workers = createWorkers({ jobs: Math.min(jobs, handins.length + 1), server, size: scenes.size, timeoutMs, launch });
  try {
    // The pages a hand-in's shaders are swapped into: where the solution page is the kit page
    // with the solution's shaders, the reference page, still open in its worker ('ref': the
    // same text once a student's shaders are in, and three page loads fewer a worker); else the
    // kit page ('kit'). The control, drawn last through the same swap, still checks them
    // against the references the solution pages drew when loaded.
    const mounts = Object.fromEntries(lessons.map((p) => [p, onlyShadersDiffer(kit[p], solution[p]) ? 'ref' : 'kit']));
    const keep = lessons.some((p) => mounts[p] === 'ref');
    const references = await renderReferences({ workers, server, root, scenes, lessons, dir: path.join(out, 'images', 'reference'), keep });
    const kitPages = lessons.filter((p) => mounts[p] === 'kit');
    if (kitPages.length) {
      fs.mkdirSync(path.join(work, 'kit'));
      server.mount(
        'kit',
        Object.fromEntries(
          kitPages.map((p) => {
            fs.writeFileSync(path.join(work, 'kit', p), kit[p]);
            return [p, path.join(work, 'kit', p)];
          }),
        ),
      );
    }
    // Each worker opens the pages it lacks now, so the start-up is over before the first hand-in.
    const kitUrl = (p) => lessonUrl(`${server.url}/${mounts[p]}`, p, scenes.size);
    await Promise.all(workers.map((w) => w.warm(lessons.map(kitUrl))));
    // The catalogue of known mistakes, drawn on the pages the hand-ins are drawn on when a page of
    // its lesson first fails.
    const diagnosis = diagnose ? createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl }) : null;
    const graded = new Array(handins.length);
    let done = 0;
    let control = null;
    onProgress({ done, total: handins.length, file: null, elapsedMs: Date.now() - started });
    const ctx = { server, kit, scenes, references, out, work, lessons, mounts, diagnosis };
    // The control goes last, so it is drawn on pages that already graded others: a state one
    // hand-in left behind would show in it.
    const queue = [...handins, await openHandin(writeControl(work, solution, lessons), kit)];
    await runWorkers(queue, workers, async (handin, i, worker) => {
      if (i === handins.length) {
        control = await gradeHandin(ctx, worker, handin, CONTROL_ID);
        return;
      }
      graded[i] = await gradeHandin(ctx, worker, handin, `h${String(i + 1).padStart(3, '0')}`);
      graded[i].reason = reasonOf(graded[i]);
      onProgress({ done: ++done, total: handins.length, file: graded[i].file, total100: graded[i].total, elapsedMs: Date.now() - started });
    });
    checkControl(control, lessons);
    const rows = graded.map((g) => ({
      file: g.file,
      group: g.group,
      total: g.total,
      reason: g.reason,
      pages: Object.fromEntries(LESSONS.map((p) => [lessonKey(p), g.pages[p]?.score ?? 0])),
    }));
    const restarts = workers.reduce((n, w) => n + w.restarts, 0);
    fs.writeFileSync(path.join(out, 'grades.csv'), gradesCsv(rows));
    const outside = against ? outsideMatches({ graded, kit, against }) : null;
    fs.writeFileSync(path.join(out, 'report.html'), reportHtml({ graded, scenes, out, lessons, restarts, outside }));
    const renders = workers.reduce((n, w) => n + w.stats.renders, 0);
    const seconds = (Date.now() - started) / 1000;
    return { rows, graded, control, restarts, renders, seconds, kit, diagnosis: diagnosis?.stats ?? null, outside };
  } finally {
    await Promise.all(workers.map((w) => w.close()));
    await server.close();
    fs.rmSync(work, { recursive: true, force: true });
  }
}
