// The hand-ins of a grading run, top to bottom, each on the next free render worker: what an
// earlier run of the same grading finished is reused (reuseFinished); every other hand-in is
// graded page by page: its shaders drawn on every scene (drawHandin), each picture compared with
// the solution's (compareImages), the page scored (pageScore), a failing page's mistakes named
// (the session's diagnosis); the control last, which must pass every scene; then the rows of
// grades.csv (writeGrades).
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { compareImages, diffImage } from '../../lesson/metric.js';
import { compiles, describeShaderError } from '../../lesson/capture.js';
import { decodePng, encodePng } from '../../infra/png.js';
import { studentSources } from './handins.js';
import { drawHandin, handinJob, lineMap, runWorkers } from './render-jobs.js';
import { checkControl } from './session.js';
import { DiagnosisTrouble } from './diagnosis.js';
import { reuseFinished } from './resume.js';
import { writeGrades } from './rows.js';
import { pageScore, totalScore } from './scores.js';

const addNew = (list, items) => {
  for (const item of items) if (!list.includes(item)) list.push(item);
};

// The scene's images on disk and its verdict; returns the student's image, decoded.
function compare(entry, got, reference, dir) {
  const image = decodePng(got.png);
  const comparison = compareImages(reference, image);
  entry.images.student = path.join(dir, `${entry.name}.png`);
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(entry.images.student, got.png);
  // The picture of the differences is shown for a failing scene only (the report, the feedback page).
  if (comparison.diffs && !comparison.pass) {
    entry.images.diff = path.join(dir, `${entry.name}.diff.png`);
    fs.writeFileSync(entry.images.diff, encodePng(diffImage(reference, comparison.diffs)));
  }
  Object.assign(entry, { pass: comparison.pass, offShare: comparison.offShare, meanDiff: comparison.meanDiff });
  entry.result = comparison.pass ? 'pass' : comparison.reason;
  return image;
}

/**
 * One lesson page of one hand-in (`prepared`, the opened hand-in's page) on `worker`: { problem,
 * compileErrors (text), shaderErrors (lab.shaderErrors' { stage, line, message } at the student's
 * lines, as data), otherErrors, lintWarnings, scenes, score, trouble, diagnosis, asGiven, diagnosisTrouble }.
 * `trouble` says a step failed twice (an endless loop, a crash): that page wants a look by hand;
 * `diagnosisTrouble` (absent otherwise) that a drawing of the catalogue did, so its mistakes were not searched. A page that
 * compiles and fails a scene gets the session's diagnosis (given the render job, to draw the page
 * again opaque where its alpha masks it); the decoded images are not kept.
 */
async function gradePage(session, worker, { page, prepared, id, scenes, composedFile }) {
  const references = session.references[page];
  const result = {
    problem: prepared.problem ?? '',
    compileErrors: [],
    shaderErrors: [],
    otherErrors: [],
    lintWarnings: [],
    scenes: [],
    score: 0,
    trouble: '',
    diagnosis: null,
    asGiven: Boolean(prepared.asGiven),
  };
  result.scenes = scenes.map((scene) => ({
    name: scene.name,
    points: scene.points,
    note: scene.note,
    pass: false,
    result: '',
    trouble: false,
    offShare: null,
    meanDiff: null,
    images: { reference: references[scene.name].file },
  }));
  if (prepared.problem) {
    for (const entry of result.scenes) entry.result = `not graded: ${prepared.problem}`;
    return result;
  }
  const { shaders, tagLines, lineDelta } = prepared;
  const job = handinJob({ page, kitUrl: session.pageUrl(page), shaders, html: lineMap(tagLines), composedFile, lineDelta });
  const rendered = await drawHandin(worker, job, scenes);
  const { compile } = rendered;
  if (compile) {
    result.shaderErrors = compile.shaderErrors;
    result.compileErrors = compile.shaderErrors.map((e) => describeShaderError(e, prepared.text));
    // A page that says it did not compile yet lists no shader error: its messages say what.
    if (!compiles(compile) && !compile.shaderErrors.length) result.compileErrors.push(...compile.errors);
    result.lintWarnings = [...compile.warnings];
    addNew(result.otherErrors, [...compile.pageErrors, ...(compiles(compile) ? compile.errors : [])]);
  }
  result.trouble = rendered.trouble ?? (compile?.failure ? `not graded: ${compile.failure} — check this hand-in by hand` : '');
  const verb = result.trouble.startsWith('timed out') ? 'timed out' : 'failed';
  const images = {};
  for (const [i, entry] of result.scenes.entries()) {
    const got = rendered.scenes[i];
    if (compile && !compiles(compile)) entry.result = 'shader does not compile';
    else if (got?.trouble || (compile?.failure && i === 0)) Object.assign(entry, { result: got?.trouble ?? result.trouble, trouble: true });
    else if (!got) entry.result = `skipped: an earlier scene of this page ${verb} twice`;
    else if (!got.png) entry.result = got.failure ?? 'no image';
    else images[entry.name] = compare(entry, got, references[entry.name].image, path.join(session.out, 'images', id, lessonKey(page)));
    if (got?.pageErrors) addNew(result.otherErrors, got.pageErrors);
  }
  result.score = pageScore(result.scenes);
  // A page handed in as the kit gave it was not done: no mistake of the catalogue is to be named on it.
  if (session.diagnosis && compile && compiles(compile) && !result.trouble && !result.asGiven) {
    try {
      result.diagnosis = await session.diagnosis.diagnose({ page, scenes: result.scenes, images, worker, job });
    } catch (err) {
      // A drawing of the catalogue failed twice: no mistake is named, and the reason says to look by hand.
      if (!(err instanceof DiagnosisTrouble)) throw err;
      result.diagnosisTrouble = err.trouble;
    }
  }
  return result;
}

/**
 * One opened hand-in (openHandin's), start to end, on `worker`; never throws (a crash
 * becomes the row's reason). `sources`, the student's shaders, are kept for course/similarity/.
 */
async function gradeHandin(session, worker, handin, id) {
  const graded = {
    id,
    file: session.shownAs(handin.file),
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
    const dir = path.join(session.work, id);
    fs.mkdirSync(dir, { recursive: true });
    for (const page of session.lessons) {
      const prepared = handin.pages[page];
      // The composed page is loaded only where the kit page has no lab.setShaders (else the worker swaps them).
      const composedFile = path.join(dir, page);
      if (prepared.composed) fs.writeFileSync(composedFile, prepared.composed);
      const scenes = session.scenes.pages[lessonKey(page)];
      graded.pages[page] = await gradePage(session, worker, { page, prepared, id, scenes, composedFile });
    }
    graded.total = totalScore(Object.fromEntries(Object.entries(graded.pages).map(([p, r]) => [p, r.score])));
  } catch (err) {
    graded.rejected = `grader crashed: ${err.message.split('\n')[0]}`;
    graded.total = 0;
  }
  return graded;
}

/**
 * gradeHandins(session, { handins, ids, records, identity, onProgress }) -> { rows,
 * graded, control, restarts }: every hand-in of `handins` (openInputs()'s) graded or reused, in
 * order, the control checked, and grades.csv written into the session's `out`. `session` is
 * openSession()'s with { scenes, lessons, out, work, shownAs }; `identity()` the run's
 * (runIdentity); onProgress({ done, total, reused, file, total100 }) once before the first hand-in
 * and after each. `restarts` counts the browser restarts of the hand-ins and the control.
 */
export async function gradeHandins(session, { handins, ids, records, identity, onProgress }) {
  const { workers, lessons, out, shownAs } = session;
  const finished = reuseFinished({ records, out, identity, handins, ids, shownAs });
  const { graded, restartsOf } = finished;
  let done = handins.length - finished.todo.length;
  let [control, controlRestarts] = [null, 0];
  const progress = { total: handins.length, reused: done };
  onProgress({ done, ...progress, file: null });
  // The control goes last, so it is drawn on pages that already graded others: a state one
  // hand-in left behind would show in it.
  await runWorkers([...finished.todo, 'control'], workers, async (i, _, worker) => {
    const before = worker.restarts;
    if (i === 'control') {
      control = await gradeHandin(session, worker, session.control, 'control');
      controlRestarts = worker.restarts - before;
      return;
    }
    graded[i] = await gradeHandin(session, worker, handins[i], ids[i]);
    finished.save(i, graded[i], worker.restarts - before);
    onProgress({ done: ++done, ...progress, file: graded[i].file, total100: graded[i].total });
  });
  try {
    checkControl(control, lessons);
  } catch (err) {
    // What this run finished is not to be trusted either: the next run grades it all again.
    if (records) fs.rmSync(records, { recursive: true, force: true });
    throw err;
  }
  const rows = writeGrades(path.join(out, 'grades.csv'), graded);
  return { rows, graded, control, restarts: controlRestarts + restartsOf.reduce((a, b) => a + b, 0) };
}
