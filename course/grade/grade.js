// The grader (README "Grading"): hand-ins in, grades.csv + report.html + images out.
// References are rendered first from the solution pages, then each hand-in's composed pages
// with the same scenes, several hand-ins at a time over one browser (course/grade/browser-pool.js).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { LESSONS, lessonKey } from '../handin/lessons.js';
import { compareImages, diffImage } from '../handin/metric.js';
import { decodePng, encodePng } from '../../tests/harness/compare.js';
import { readKitPages } from '../kit/pages.js';
import { loadScenes, DEFAULT_SCENES } from './scenes.js';
import { listHandins, openHandin, shiftLines } from './handins.js';
import { startGradeServer } from './server.js';
import { createBrowserPool } from './browser-pool.js';
import { sceneUrl } from './render.js';
import { renderReferences, renderThrough as render, runQueue } from './references.js';
import { pageScore, totalScore, gradesCsv } from './score.js';
import { reportHtml } from './report.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const RENDER_TIMEOUT_MS = 30_000;
// js/lab.js reports shader compile errors in window.lab.errors as text naming the shader and
// its stage ("Error in the fragment shader of phong.html ..."), at HTML line numbers.
const SHADER_ERROR = /shader/i;
const STAGE = /\b(vertex|fragment)\b/i;

function writePng(file, image) {
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, encodePng(image));
}

/** Grades one lesson page of a hand-in (already mounted at `base`); fills `result`. */
async function gradePage({ pool, base, page, prepared, scenes, size, references, out, id }) {
  const result = { problem: prepared.problem ?? '', compileErrors: [], otherErrors: [], lintWarnings: [], scenes: [], score: 0 };
  let stop = prepared.problem ? `not graded: ${prepared.problem}` : '';
  for (const scene of scenes) {
    const entry = { name: scene.name, points: scene.points, note: scene.note, pass: false, result: '', offShare: null, meanDiff: null, images: {} };
    entry.images.reference = references[scene.name].file;
    result.scenes.push(entry);
    if (stop) {
      entry.result = stop;
      continue;
    }
    const r = await render(pool, sceneUrl(base, page, size, scene.params), size);
    if (r.timedOut) {
      entry.result = 'timed out';
      stop = 'skipped: an earlier scene of this page timed out';
      continue;
    }
    const errors = r.errors.map((e) => shiftLines(e, prepared.lineDelta[STAGE.exec(e)?.[1].toLowerCase()] ?? 0));
    result.compileErrors.push(...errors.filter((e) => SHADER_ERROR.test(e) && !result.compileErrors.includes(e)));
    result.otherErrors.push(...errors.filter((e) => !SHADER_ERROR.test(e) && !result.otherErrors.includes(e)));
    for (const w of r.warnings ?? []) {
      const shifted = shiftLines(w, prepared.lineDelta[STAGE.exec(w)?.[1].toLowerCase()] ?? 0);
      if (!result.lintWarnings.includes(shifted)) result.lintWarnings.push(shifted);
    }
    if (result.compileErrors.length) {
      entry.result = 'shader does not compile';
      stop = 'shader does not compile';
      continue;
    }
    if (!r.png) {
      entry.result = r.failure;
      continue;
    }
    const actual = decodePng(r.png);
    const reference = references[scene.name].image;
    const comparison = compareImages(reference, actual);
    const dir = path.join(out, 'images', id, lessonKey(page));
    entry.images.student = path.join(dir, `${scene.name}.png`);
    fs.mkdirSync(dir, { recursive: true });
    fs.writeFileSync(entry.images.student, r.png);
    if (comparison.diffs) {
      entry.images.diff = path.join(dir, `${scene.name}.diff.png`);
      writePng(entry.images.diff, diffImage(reference, comparison.diffs));
    }
    Object.assign(entry, { pass: comparison.pass, offShare: comparison.offShare, meanDiff: comparison.meanDiff });
    entry.result = comparison.pass ? 'pass' : comparison.reason;
  }
  result.score = pageScore(result.scenes);
  return result;
}

/** One hand-in, start to end; never throws (a crash becomes the row's reason). */
async function gradeHandin(ctx, file, index) {
  const id = `h${String(index + 1).padStart(3, '0')}`;
  const relative = path.relative(process.cwd(), file);
  const display = relative && !relative.startsWith('..') ? relative : file;
  const graded = { id, file: display, group: null, rejected: '', warnings: [], readme: null, pages: {}, total: 0, reason: '' };
  try {
    const handin = await openHandin(file, ctx.kit);
    Object.assign(graded, { group: handin.group, rejected: handin.rejected, warnings: handin.warnings, readme: handin.readme });
    if (handin.rejected) return graded;
    const dir = path.join(ctx.work, id);
    fs.mkdirSync(dir, { recursive: true });
    const mounted = {};
    for (const [page, prepared] of Object.entries(handin.pages)) {
      if (!prepared.composed) continue;
      mounted[page] = path.join(dir, page);
      fs.writeFileSync(mounted[page], prepared.composed);
    }
    ctx.server.mount(id, mounted);
    try {
      for (const page of ctx.lessons) {
        graded.pages[page] = await gradePage({
          ...ctx, base: `${ctx.server.url}/${id}`, page, prepared: handin.pages[page],
          scenes: ctx.scenes.pages[lessonKey(page)], references: ctx.references[page], id,
        });
      }
    } finally {
      ctx.server.unmount(id);
    }
    graded.total = totalScore(Object.fromEntries(Object.entries(graded.pages).map(([p, r]) => [p, r.score])));
  } catch (err) {
    graded.rejected = `grader crashed: ${err.message.split('\n')[0]}`;
    graded.total = 0;
  }
  return graded;
}

function reasonOf(graded) {
  if (graded.rejected) return graded.rejected;
  const parts = [];
  for (const [page, r] of Object.entries(graded.pages)) {
    if (r.problem) parts.push(r.problem);
    else if (r.compileErrors.length) parts.push(`${page}: shader does not compile`);
    const timedOut = r.scenes.filter((s) => s.result === 'timed out').map((s) => s.name);
    if (timedOut.length) parts.push(`${page}: ${timedOut.join(', ')} timed out`);
  }
  return [...parts, ...graded.warnings].join('; ');
}

/**
 * grade({ inputs, out, sceneFiles, jobs, timeoutMs, root, onProgress, launch, workRoot }) -> { rows, graded, restarts }.
 * Writes out/grades.csv, out/report.html and out/images/; uses a temporary folder inside
 * workRoot (default: the system's) for the composed pages, and removes it.
 */
export async function grade({
  inputs, out = 'grading', sceneFiles = [DEFAULT_SCENES], jobs = os.availableParallelism(), timeoutMs = RENDER_TIMEOUT_MS,
  root = REPO_ROOT, onProgress = () => {}, launch, workRoot = os.tmpdir(),
}) {
  const scenes = loadScenes(sceneFiles);
  const { kit } = readKitPages(root);
  const files = listHandins(inputs);
  const lessons = LESSONS.filter((p) => scenes.pages[lessonKey(p)]?.length);
  out = path.resolve(out);
  fs.mkdirSync(out, { recursive: true });
  const work = fs.mkdtempSync(path.join(workRoot, 'shader-lab-grade-'));
  const server = await startGradeServer({ root });
  const pool = createBrowserPool({ timeoutMs, ...(launch ? { launch } : {}) });
  try {
    const references = await renderReferences({ pool, server, root, scenes, lessons, dir: path.join(out, 'images', 'reference'), jobs });
    const graded = new Array(files.length);
    let done = 0;
    onProgress({ done, total: files.length, file: null });
    const ctx = { pool, server, kit, scenes, size: scenes.size, references, out, work, lessons };
    await runQueue(files, jobs, async (file, i) => {
      graded[i] = await gradeHandin(ctx, file, i);
      graded[i].reason = reasonOf(graded[i]);
      onProgress({ done: ++done, total: files.length, file: graded[i].file, total100: graded[i].total });
    });
    const rows = graded.map((g) => ({
      file: g.file, group: g.group, total: g.total, reason: g.reason,
      pages: Object.fromEntries(LESSONS.map((p) => [lessonKey(p), g.pages[p]?.score ?? 0])),
    }));
    fs.writeFileSync(path.join(out, 'grades.csv'), gradesCsv(rows));
    fs.writeFileSync(path.join(out, 'report.html'), reportHtml({ graded, scenes, out, lessons, restarts: pool.restarts }));
    return { rows, graded, restarts: pool.restarts };
  } finally {
    await pool.close();
    await server.close();
    fs.rmSync(work, { recursive: true, force: true });
  }
}
