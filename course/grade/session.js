// What a grading run draws with, set up before the first hand-in and taken down after the last:
// the grade server, the render workers (a browser each, one warm page per lesson), the
// references drawn from the solution pages, the pages the hand-ins' shaders are swapped into,
// the catalogue of known mistakes, and the control: the solution's own pages zipped as a
// student's hand-in, graded last through the same path, which must pass every scene or no
// grade is written. None of it reads a hand-in.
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
 * openSession({ root, pages: { kit, solution }, scenes, lessons, jobs, timeoutMs, launch, out,
 * work, diagnose, drawings }) -> { server, workers, references, pageUrl(page), diagnosis (null without
 * `diagnose`), control (the control hand-in, opened), close() }. `drawings`: where the catalogue's
 * drawings are recorded and looked up (openDrawings()), or null. `jobs` workers at most; the
 * references go to out/images/reference; `work` is a folder for the kit pages and the control.
 */
export async function openSession({
  root,
  pages: { kit, solution },
  scenes,
  lessons,
  jobs,
  timeoutMs,
  launch,
  out,
  work,
  diagnose,
  drawings,
}) {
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
    const diagnosis = diagnose ? createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl: pageUrl, drawings }) : null;
    const control = await openHandin(writeControl(work, solution, lessons), kit);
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
