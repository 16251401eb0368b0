// The grader (README "Grading"): hand-ins in, grades.csv + report.html + images out. A run
// opens its session (openSession: the browsers, the references drawn from the solution pages,
// the catalogue of mistakes, the control), grades the hand-ins (gradeHandins, which writes
// grades.csv), and writes the report from what they returned. With `records`, each hand-in
// finished is recorded and a run started again reuses it.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { loadScenes, DEFAULT_SCENES } from './scenes.js';
import { openInputs } from './handins.js';
import { openSession, openRenderer as openSessionRenderer } from './session.js';
import { readKitPages } from '../kit/pages.js';
import { gradeHandins } from './grade-handins.js';
import { reportHtml } from './report.js';
import { graderVersion, runIdentity } from './resume.js';
import { openDrawings } from './drawings.js';
import { outsideMatches } from '../similarity/write.js';
import { removeWithProcess } from '../../infra/reaper.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const RENDER_TIMEOUT_MS = 30_000;
// The catalogue's drawings, recorded beside the finished hand-ins (a folder the records never name).
const DRAWINGS = 'drawings';

// A folder for the run's composed pages (the students' shaders among them), removed when the run
// ends, and by the reaper when the process is killed before it can (infra/reaper.js).
function workFolder(root, prefix) {
  const work = fs.mkdtempSync(path.join(root, prefix));
  const forget = removeWithProcess(work);
  return {
    work,
    remove() {
      fs.rmSync(work, { recursive: true, force: true });
      forget();
    },
  };
}

// The renders and the browser restarts the render workers have counted so far.
const counts = (workers) => ({
  renders: workers.reduce((n, w) => n + w.stats.renders, 0),
  restarts: workers.reduce((n, w) => n + w.restarts, 0),
});

/** A hand-in's file as grades.csv names it: relative to the working folder when inside it. */
export function relativeToCwd(file) {
  const relative = path.relative(process.cwd(), file);
  return relative && !relative.startsWith('..') ? relative : file;
}

/**
 * grade({ inputs | opened, out, sceneFiles, jobs, timeoutMs, root, onProgress, launch, workRoot, diagnose, lang, similar, against, records, shownAs, renderer })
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
 * reason or feedback depends on it). `renderer`: an openRenderer() of the same root, scenes and
 * time limit to draw with (then `jobs` and `launch` are its), kept open for the caller's next grading.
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
  renderer = null,
}) {
  const started = Date.now();
  const scenes = loadScenes(sceneFiles);
  const { pages, handins } = opened ?? (await openInputs(inputs, root));
  const { kit, solution } = pages;
  const lessons = LESSONS.filter((p) => scenes.pages[lessonKey(p)]?.length);
  out = path.resolve(out);
  fs.mkdirSync(out, { recursive: true });
  const { work, remove } = workFolder(workRoot, 'shader-lab-grade-');
  let session = null;
  // This run's identity, once its references are drawn: what an earlier run of the same grading
  // finished, and the catalogue's drawings it recorded, are reused under it only.
  let runId = null;
  const identity = () =>
    (runId ??= runIdentity({
      version: graderVersion(root),
      pages: { kit, solution },
      scenes,
      references: session.references,
      timeoutMs,
      diagnose,
    }));
  const drawings = records ? openDrawings({ dir: path.join(records, DRAWINGS), identity }) : null;
  try {
    const options = {
      root,
      pages,
      scenes,
      lessons,
      jobs: Math.min(jobs, handins.length + 1),
      timeoutMs,
      launch,
      out,
      work,
      diagnose,
      drawings,
      renderer,
    };
    // A shared renderer's workers count the gradings before this one too: this run's renders and
    // restarts are what they count from here (the references included when the run opens its own).
    const before = counts(renderer?.workers ?? []);
    session = { ...(await openSession(options)), scenes, lessons, out, work, shownAs };
    const { workers, diagnosis } = session;
    const ids = handins.map((_, i) => `h${String(i + 1).padStart(3, '0')}`);
    const opening = counts(workers);
    const progress = (event) => onProgress({ ...event, elapsedMs: Date.now() - started });
    const run = await gradeHandins(session, { handins, ids, records, identity, onProgress: progress });
    const { rows, graded, control } = run;
    // How often a step went over the time limit (or crashed) and was retried depends on how busy
    // the machine was, not on the hand-ins: the command's summary says it, no output file does.
    const restarts = opening.restarts - before.restarts + run.restarts;
    const outside = against ? outsideMatches({ graded, kit, against }) : null;
    const report = reportHtml({ graded, scenes, out, lessons, lang, root, similar: similar(graded, kit), outside });
    fs.writeFileSync(path.join(out, 'report.html'), report);
    const renders = counts(workers).renders - before.renders;
    const seconds = (Date.now() - started) / 1000;
    return { rows, graded, control, restarts, renders, seconds, kit, scenes, diagnosis: diagnosis?.stats ?? null, outside };
  } finally {
    await session?.close();
    remove();
  }
}

/**
 * openRenderer({ root, sceneFiles, jobs, timeoutMs, launch, workRoot }) -> what grade({ renderer })
 * draws with (the session's openRenderer: browsers, warm pages, references) for the solution and
 * kit pages of `root` and the scenes of `sceneFiles`, so that several classes graded one after
 * another in one process open their browsers and draw their references once. close() takes it
 * down and removes its folder (in workRoot).
 */
export async function openRenderer({
  root = REPO_ROOT,
  sceneFiles = [DEFAULT_SCENES],
  jobs = os.availableParallelism(),
  timeoutMs = RENDER_TIMEOUT_MS,
  launch,
  workRoot = os.tmpdir(),
} = {}) {
  const scenes = loadScenes(sceneFiles);
  const lessons = LESSONS.filter((p) => scenes.pages[lessonKey(p)]?.length);
  const { work, remove } = workFolder(workRoot, 'shader-lab-renderer-');
  try {
    const renderer = await openSessionRenderer({ root, pages: readKitPages(root), scenes, lessons, jobs, timeoutMs, launch, work });
    return { ...renderer, close: () => renderer.close().finally(remove) };
  } catch (err) {
    remove();
    throw err;
  }
}
