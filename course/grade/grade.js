// The grader (README "Grading"): hand-ins in, grades.csv + report.html + images out.
// References are rendered first from the solution pages; then each hand-in's pages, several
// hand-ins at a time, one per render worker (a browser each, one warm
// page per lesson); last the control, the solution's pages graded as one more hand-in through
// the same path, which must score 100 on every scene or no grades are written. With `records`, each
// hand-in finished is recorded and a run started again reuses it (reuseFinished).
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
import { graderVersion, reuseFinished, runIdentity } from './resume.js';
import { outsideMatches } from '../similarity/write.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const RENDER_TIMEOUT_MS = 30_000;
const CONTROL_ID = 'control';

/**
 * One opened hand-in (openHandin's), start to end, on `worker`; never throws (a crash
 * becomes the row's reason). `sources`, the student's shaders, are kept for course/similarity/.
 */
async function gradeHandin(ctx, worker, handin, id) {
  const graded = {
    id,
    file: ctx.shownAs(handin.file),
    group: null,
    rejected: '',
    warnings: [],
    readme: null,
    pages: {},
    total: 0,
    reason: '',
  };
  try {
    if (handin.crashed) throw new Error(handin.crashed);
    Object.assign(graded, { group: handin.group, rejected: handin.rejected, warnings: handin.warnings, readme: handin.readme });
    if (handin.rejected) return graded;
    graded.sources = studentSources(handin);
    const dir = path.join(ctx.work, id);
    fs.mkdirSync(dir, { recursive: true });
    for (const page of ctx.lessons) {
      const prepared = handin.pages[page];
      // The composed page is loaded only where the kit page has no lab.setShaders (else the worker swaps them).
      const composedFile = path.join(dir, page);
      if (prepared.composed) fs.writeFileSync(composedFile, prepared.composed);
      graded.pages[page] = await gradePage({
        worker,
        page,
        prepared,
        composedFile,
        id,
        out: ctx.out,
        kitUrl: ctx.pageUrl(page),
        scenes: ctx.scenes.pages[lessonKey(page)],
        references: ctx.references[page],
        diagnose: ctx.diagnosis && ((found) => ctx.diagnosis.diagnose({ ...found, page, worker })),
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

/** A hand-in's file as grades.csv names it: relative to the working folder when inside it. */
export function relativeToCwd(file) {
  const relative = path.relative(process.cwd(), file);
  return relative && !relative.startsWith('..') ? relative : file;
}

/**
 * grade({ inputs | opened, out, sceneFiles, jobs, timeoutMs, root, onProgress, launch, workRoot, diagnose, lang, similar, against, records, shownAs })
 * -> { rows, graded, control, restarts, renders, seconds, kit, scenes, diagnosis, outside }. `opened` is openInputs()'s
 * { pages, handins } when the caller opened them (course/moodle/ does, to unpack bulk downloads
 * first); else `inputs` are opened here. Writes grades.csv, report.html
 * and images/ into `out`; uses a temporary folder inside workRoot (default: the system's) for the
 * composed pages, and removes it. `timeoutMs` bounds a step that runs a student's shaders
 * (the render workers give retries and pristine pages RETRY_FACTOR times as much).
 * onProgress({ done, total, reused, file, total100, elapsedMs }) after the references and each hand-in
 * (`reused`: how many of `done` were finished by an earlier run and not graded again).
 * `diagnose` (default true): name the known mistake a failing page matches (createDiagnosis;
 * `diagnosis` returns what it drew); no grade depends on it. `records` (default none): the folder
 * where each hand-in finished is recorded, and an earlier run's records are reused from; their
 * images are in out/images. `shownAs(file)`: the name grades.csv gives a hand-in's file (default:
 * relative to the working folder). `lang` ('es' or 'en'): report.html's language; `similar(graded,
 * kit)`: the pairs of hand-ins its table flags as alike ([{ a, b, score }] by id;
 * the similarity room's pairs), none by default.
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
  lang = 'es',
  similar = () => [],
  against = null,
  records = null,
  shownAs = relativeToCwd,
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
    // The page each lesson's hand-ins are drawn on, the one the mistakes are drawn on too. Each
    // worker opens the pages it lacks now, so the start-up is over before the first hand-in.
    const pageUrl = (p) => lessonUrl(`${server.url}/${mounts[p]}`, p, scenes.size);
    await Promise.all(workers.map((w) => w.warm(lessons.map(pageUrl))));
    // The catalogue of known mistakes, drawn on the pages the hand-ins are drawn on when a page of
    // its lesson first fails.
    const diagnosis = diagnose ? createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl: pageUrl }) : null;
    const ids = handins.map((_, i) => `h${String(i + 1).padStart(3, '0')}`);
    const restartsBefore = workers.reduce((n, w) => n + w.restarts, 0);
    // What an earlier run of the same grading finished, under this run's identity.
    const identity = () => runIdentity({ version: graderVersion(root), pages: { kit, solution }, scenes, references, timeoutMs, diagnose });
    const finished = reuseFinished({ records, out, identity, handins, ids, shownAs });
    const { graded, restartsOf } = finished;
    let done = handins.length - finished.todo.length;
    let control = null;
    let controlRestarts = 0;
    const progress = { total: handins.length, reused: done };
    onProgress({ done, ...progress, file: null, elapsedMs: Date.now() - started });
    const ctx = { server, kit, scenes, references, out, work, lessons, pageUrl, diagnosis, shownAs };
    // The control goes last, so it is drawn on pages that already graded others: a state one
    // hand-in left behind would show in it.
    const queue = [...finished.todo, 'control'];
    const controlHandin = await openHandin(writeControl(work, solution, lessons), kit);
    await runWorkers(queue, workers, async (i, _, worker) => {
      const before = worker.restarts;
      if (i === 'control') {
        control = await gradeHandin(ctx, worker, controlHandin, CONTROL_ID);
        controlRestarts = worker.restarts - before;
        return;
      }
      graded[i] = await gradeHandin(ctx, worker, handins[i], ids[i]);
      graded[i].reason = reasonOf(graded[i]);
      finished.save(i, graded[i], worker.restarts - before);
      onProgress({ done: ++done, ...progress, file: graded[i].file, total100: graded[i].total, elapsedMs: Date.now() - started });
    });
    try {
      checkControl(control, lessons);
    } catch (err) {
      // What this run finished is not to be trusted either: the next run grades it all again.
      if (records) fs.rmSync(records, { recursive: true, force: true });
      throw err;
    }
    const rows = graded.map((g) => ({
      file: g.file,
      group: g.group,
      total: g.total,
      reason: g.reason,
      pages: Object.fromEntries(LESSONS.map((p) => [lessonKey(p), g.pages[p]?.score ?? 0])),
    }));
    // Counted per hand-in, so a run started again reports what an uncut one would.
    const restarts = restartsBefore + controlRestarts + restartsOf.reduce((a, b) => a + b, 0);
    fs.writeFileSync(path.join(out, 'grades.csv'), gradesCsv(rows));
    const outside = against ? outsideMatches({ graded, kit, against }) : null;
    fs.writeFileSync(
      path.join(out, 'report.html'),
      reportHtml({ graded, scenes, out, lessons, restarts, lang, root, similar: similar(graded, kit), outside }),
    );
    const renders = workers.reduce((n, w) => n + w.stats.renders, 0);
    const seconds = (Date.now() - started) / 1000;
    return { rows, graded, control, restarts, renders, seconds, kit, scenes, diagnosis: diagnosis?.stats ?? null, outside };
  } finally {
    await Promise.all(workers.map((w) => w.close()));
    await server.close();
    fs.rmSync(work, { recursive: true, force: true });
  }
}
