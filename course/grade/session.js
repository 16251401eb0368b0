// What a grading run draws with, set up before the first hand-in and taken down after the last
// (or, the part no run owns, opened once for several runs: openRenderer): the grade server, the
// render workers (a browser each, one warm page per lesson), the references drawn from the
// solution pages, the pages the hand-ins' shaders are swapped into, the catalogue of known
// mistakes, and the control: the solution's own pages zipped as a student's hand-in, graded last
// through the same path, which must pass every scene or no grade is written. None of it reads a
// hand-in.
import fs from 'node:fs';
import path from 'node:path';
import { zipSync, strToU8 } from 'fflate';
import { onlyShadersDiffer } from '../kit/pages.js';
import { openHandin } from './handins.js';
import { startGradeServer } from './server.js';
import { createWorkers } from './render.js';
import { lessonUrl } from './render-jobs.js';
import { renderReferences } from './references.js';
import { createDiagnosis } from './diagnosis.js';

/**
 * openRenderer({ root, pages: { kit, solution }, scenes, lessons, jobs, timeoutMs, launch, work })
 * -> { server, workers, references, referenceDir, pageUrl(page), fits(run), close() }: what a
 * grading draws with, none of it a run's: the grade server, `jobs` render workers with their
 * pages warm, and the references, drawn into `work`/reference (`work` a folder of its own, which
 * close() leaves for the caller to remove). Gradings of the same pages and scenes in one process
 * (a course tool grading its classes one after another) can share one, each starting at its
 * first hand-in; fits(run) says whether a run's { root, pages, scenes, lessons, timeoutMs } are
 * the ones it was opened with.
 */
export async function openRenderer({ root, pages: { kit, solution }, scenes, lessons, jobs, timeoutMs, launch, work }) {
  fs.mkdirSync(work, { recursive: true });
  const server = await startGradeServer({ root });
  const workers = createWorkers({ jobs, server, size: scenes.size, timeoutMs, launch });
  const close = async () => {
    await Promise.all(workers.map((w) => w.close()));
    await server.close();
  };
  try {
    // The pages a hand-in's shaders are swapped into: where the solution page is the kit page
    // with the solution's shaders, the reference page, still open in its worker ('ref': the
    // same text once a student's shaders are in, and three page loads fewer a worker); else the
    // kit page ('kit'). The control, drawn last through the same swap, still checks them
    // against the references the solution pages drew when loaded.
    const mounts = Object.fromEntries(lessons.map((p) => [p, onlyShadersDiffer(kit[p], solution[p]) ? 'ref' : 'kit']));
    const keep = lessons.some((p) => mounts[p] === 'ref');
    const referenceDir = path.join(work, 'reference');
    const references = await renderReferences({ workers, server, root, scenes, lessons, dir: referenceDir, keep });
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
    const opened = JSON.stringify({ root, kit, solution, scenes, lessons, timeoutMs });
    const fits = (run) =>
      opened ===
      JSON.stringify({
        root: run.root,
        kit: run.pages.kit,
        solution: run.pages.solution,
        scenes: run.scenes,
        lessons: run.lessons,
        timeoutMs: run.timeoutMs,
      });
    return { server, workers, references, referenceDir, pageUrl, fits, close };
  } catch (err) {
    await close();
    throw err;
  }
}

/**
 * openSession({ root, pages: { kit, solution }, scenes, lessons, jobs, timeoutMs, launch, out,
 * work, diagnose, drawings, renderer }) -> { server, workers, references, pageUrl(page), diagnosis (null without
 * `diagnose`), control (the control hand-in, opened), close() }. `drawings`: where the catalogue's
 * drawings are recorded and looked up (openDrawings()), or null. `renderer`: an openRenderer()
 * the run draws with (its caller closes it), else one of `jobs` workers is opened for the run
 * and closed with it. The references are copied to out/images/reference; `work` is a folder for
 * the kit pages and the control.
 */
export async function openSession({
  root,
  pages,
  scenes,
  lessons,
  jobs,
  timeoutMs,
  launch,
  out,
  work,
  diagnose,
  drawings,
  renderer = null,
}) {
  if (renderer && !renderer.fits({ root, pages, scenes, lessons, timeoutMs })) {
    throw new Error(
      'session: the renderer given was opened for other pages, scenes or time limit; open one with the options of this grading',
    );
  }
  const own = renderer
    ? null
    : await openRenderer({ root, pages, scenes, lessons, jobs, timeoutMs, launch, work: path.join(work, 'renderer') });
  const { server, workers, pageUrl, referenceDir } = renderer ?? own;
  const close = async () => own?.close();
  try {
    // Each run's report and feedback show the references from its own folder.
    const dir = path.join(out, 'images', 'reference');
    fs.cpSync(referenceDir, dir, { recursive: true });
    const references = Object.fromEntries(
      Object.entries((renderer ?? own).references).map(([page, byScene]) => [
        page,
        Object.fromEntries(
          Object.entries(byScene).map(([name, r]) => [name, { ...r, file: path.join(dir, path.relative(referenceDir, r.file)) }]),
        ),
      ]),
    );
    // The catalogue of known mistakes, drawn on the pages the hand-ins are drawn on when a page of
    // its lesson first fails.
    const diagnosis = diagnose
      ? createDiagnosis({ solution: pages.solution, kit: pages.kit, scenes, references, lessons, work, kitUrl: pageUrl, drawings })
      : null;
    const control = await openHandin(writeControl(work, pages.solution, lessons), pages.kit);
    return { server, workers, references, pageUrl, diagnosis, control, close };
  } catch (err) {
    await close();
    throw err;
  }
}

/** The control hand-in: the solution pages, zipped as a student's would be. */
function writeControl(work, solution, lessons) {
  const file = path.join(work, 'VID_practica03_Grupo00.zip');
  fs.writeFileSync(file, zipSync(Object.fromEntries(lessons.map((p) => [p, strToU8(solution[p])]))));
  return file;
}

/** Throws unless the control passed every scene: then a grade would say more about the grader. */
export function checkControl(control, lessons) {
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
