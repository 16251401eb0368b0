// Reference images: each scene rendered from the solution pages at the repository root, by the
// same render workers as the hand-ins (one warm page per lesson, a
// scene per lab.reset), so a correct hand-in matches to the byte. The grader renders them at
// the start of every run; the kit builder renders the public scenes into the kit for the
// hand-in page's self-check, with the signatures of the known mistakes (per-cell differences, cellDiffs).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { decodePng } from '../../infra/png.js';
import { describeShaderError } from '../../lesson/capture.js';
import { compareImages } from '../../lesson/metric.js';
import { cellDiffs, encodeCells, CELL } from '../../lesson/signature.js';
import { readKitPages } from '../kit/pages.js';
import { createDiagnosis } from './diagnosis.js';
import { createWorkers, lessonUrl, runWorkers } from './render.js';
import { startGradeServer } from './server.js';
import { loadScenes } from './scenes.js';

const REFERENCE_TIMEOUT_MS = 60_000;

// What is wrong with one rendered solution page, or '' when nothing is.
function problemOf(rendered, scenes) {
  if (rendered.trouble) return rendered.trouble;
  const { compile } = rendered;
  const reported = [...compile.shaderErrors.map((e) => describeShaderError(e)), ...compile.errors, ...compile.pageErrors];
  if (compile.failure || reported.length) return compile.failure ?? reported.join('; ');
  for (const [i, scene] of scenes.entries()) {
    const r = rendered.scenes[i];
    const trouble = !r?.png ? (r?.failure ?? 'no image') : [...r.errors, ...r.pageErrors].join('; ');
    if (trouble) return `scene ${scene.name}: ${trouble}`;
  }
  return '';
}

/** The record beside the references of what drew them: { renderer } (the hand-in page reads it). */
export const MADE_BY = 'made-by.json';

/** The known mistakes' signatures beside the references (the hand-in page reads them). */
export const SIGNATURES = 'mistakes.json';

const round = (x) => Number(x.toPrecision(4));

/**
 * The signatures file of the catalogue's drawn entries (the diagnosis's drawn()):
 * { cell, pages: { phong: [{ id, name, what, inspect, scenes: { scene: { offShare, meanDiff, cells } } }] } }.
 * Names and what to check, numbers: never an entry's edits or images.
 */
export function signatureFile(drawn, references) {
  const pages = {};
  for (const { mistake, images } of drawn) {
    const scenes = {};
    for (const [name, image] of Object.entries(images)) {
      const reference = references[mistake.page][name].image;
      const { offShare, meanDiff } = compareImages(reference, image);
      scenes[name] = { offShare: round(offShare), meanDiff: round(meanDiff), cells: encodeCells(cellDiffs(reference, image)) };
    }
    (pages[lessonKey(mistake.page)] ??= []).push({
      id: mistake.id,
      name: mistake.name,
      what: mistake.what,
      inspect: mistake.inspect,
      scenes,
    });
  }
  return { cell: CELL, pages };
}

/**
 * Renders every scene of `lessons` from the solution pages, mounted as /ref/ on `server`, into
 * `dir`/<page>/<scene>.png, and the MADE_BY record into `dir`. Returns { 'phong.html': { sceneName: { file,
 * image, png } } }. Throws if the solution itself fails a scene: grading against a broken
 * reference would be meaningless. `keep`: the /ref/ mount and the workers' pages stay, for the
 * hand-ins (the grading run's, where onlyShadersDiffer allows); else both go once drawn.
 */
export async function renderReferences({ workers, server, root, scenes, lessons, dir, keep = false }) {
  server.mount('ref', Object.fromEntries(lessons.map((p) => [p, path.join(root, p)])));
  const references = Object.fromEntries(lessons.map((p) => [p, {}]));
  try {
    await runWorkers(lessons, workers, async (page, _, worker) => {
      const list = scenes.pages[lessonKey(page)];
      const rendered = await worker.renderPage({ kind: 'reference', url: lessonUrl(`${server.url}/ref`, page, scenes.size) }, list);
      const problem = problemOf(rendered, list);
      if (problem) {
        throw new Error(`references: the solution's ${page} fails: ${problem}; fix the solution page or the scene file`);
      }
      fs.mkdirSync(dir, { recursive: true });
      fs.writeFileSync(path.join(dir, MADE_BY), `${JSON.stringify({ renderer: rendered.compile.renderer })}\n`);
      for (const [i, scene] of list.entries()) {
        const { png } = rendered.scenes[i];
        const file = path.join(dir, lessonKey(page), `${scene.name}.png`);
        fs.mkdirSync(path.dirname(file), { recursive: true });
        fs.writeFileSync(file, png);
        references[page][scene.name] = { file, image: decodePng(png), png };
      }
    });
  } finally {
    if (!keep) {
      server.unmount('ref');
      await Promise.all(workers.map((w) => w.closePages()));
    }
  }
  return references;
}

/**
 * Renders the scenes of `sceneFiles` from the solution pages of `root` into `dir`, with
 * browsers and a server of their own (the kit builder's self-check images), and the known
 * mistakes' signatures into `dir`'s SIGNATURES file (drawn on the same pages). Returns the scene count.
 */
export async function renderReferenceSet({ root, sceneFiles, dir, jobs = 2, timeoutMs = REFERENCE_TIMEOUT_MS }) {
  const scenes = loadScenes(sceneFiles);
  const lessons = LESSONS.filter((p) => scenes.pages[lessonKey(p)]?.length);
  const server = await startGradeServer({ root });
  const workers = createWorkers({ jobs, server, size: scenes.size, timeoutMs });
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-signatures-'));
  try {
    const refs = await renderReferences({ workers, server, root, scenes, lessons, dir, keep: true });
    const { solution, kit } = readKitPages(root);
    // The mistakes are transforms of the solution page, so they are drawn on it.
    const solutionUrl = (p) => lessonUrl(`${server.url}/ref`, p, scenes.size);
    const diagnosis = createDiagnosis({ solution, kit, scenes, references: refs, lessons, work, kitUrl: solutionUrl });
    await diagnosis.render(workers);
    fs.writeFileSync(path.join(dir, SIGNATURES), `${JSON.stringify(signatureFile(await diagnosis.drawn(), refs))}\n`);
    return Object.values(refs).reduce((n, page) => n + Object.keys(page).length, 0);
  } finally {
    await Promise.all(workers.map((w) => w.close()));
    await server.close();
    fs.rmSync(work, { recursive: true, force: true });
  }
}
