// What the kit's hand-in page self-checks against, drawn by the kit builder: the public scenes
// rendered from the solution pages (the grader's references, by the grader's render workers) and
// beside them each known mistake's signature (signatureOf), so the self-check can say which mistake
// a failing page looks like while the kit holds neither the mistakes' code nor their images.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { signatureOf, CELL } from '../../lesson/signature.js';
import { acrossRenderers } from '../../lesson/metric-across.js';
import { readKitPages } from './pages.js';
import { EQUIVALENT } from '../mistakes/catalogue.js';
import { renderReferences } from '../grade/references.js';
import { createDiagnosis } from '../grade/diagnosis.js';
import { createWorkers } from '../grade/render.js';
import { lessonUrl } from '../grade/render-jobs.js';
import { startGradeServer } from '../grade/server.js';
import { loadScenes } from '../grade/scenes.js';

const REFERENCE_TIMEOUT_MS = 60_000;

/** The known mistakes' signatures beside the references (the hand-in page reads them). */
export const SIGNATURES = 'mistakes.json';

/**
 * The signatures file of the catalogue's drawn entries ([{ mistake, images: { scene: image } }]):
 * { cell, pages: { phong: [{ id, name, what, inspect, equivalent?: [{ set, with }], scenes: { scene: signatureOf() } }] } }.
 * Names and what to check, numbers: never an entry's edits or images. `references`:
 * { page: { scene: { image } } }.
 */
export function signatureFile(drawn, references) {
  const pages = {};
  for (const { mistake, images } of drawn) {
    const scenes = {};
    const across = acrossRenderers(lessonKey(mistake.page));
    for (const [name, image] of Object.entries(images)) scenes[name] = signatureOf(references[mistake.page][name].image, image, across);
    const { id, name, what, inspect } = mistake;
    // The sets the catalogue declares draw what this entry does (EQUIVALENT), by id.
    const equivalent = EQUIVALENT.filter((q) => q.id === id).map((q) => ({ set: q.set, with: q.with }));
    (pages[lessonKey(mistake.page)] ??= []).push({ id, name, what, inspect, ...(equivalent.length ? { equivalent } : {}), scenes });
  }
  return { cell: CELL, pages };
}

/**
 * Renders the scenes of `sceneFiles` from the solution pages of `root` into `dir` (with the
 * grader's made-by record), with browsers and a server of their own, and the known mistakes'
 * signatures into `dir`'s SIGNATURES file, drawn on the same pages. Returns the scene count.
 * `drawings` (openDrawings()'s, or null): where each entry's renders are recorded as drawn, and
 * looked up first, by entry id; never inside `dir`, which ships. Whoever checks the catalogue
 * against these signatures then checks the very renders they were made from.
 */
export async function renderSelfCheckFiles({ root, sceneFiles, dir, jobs = 2, timeoutMs = REFERENCE_TIMEOUT_MS, drawings = null }) {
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
    const diagnosis = createDiagnosis({ solution, kit, scenes, references: refs, lessons, work, kitUrl: solutionUrl, drawings });
    await diagnosis.render(workers);
    fs.writeFileSync(path.join(dir, SIGNATURES), `${JSON.stringify(signatureFile(await diagnosis.drawn(), refs))}\n`);
    return Object.values(refs).reduce((n, page) => n + Object.keys(page).length, 0);
  } finally {
    await Promise.all(workers.map((w) => w.close()));
    await server.close();
    fs.rmSync(work, { recursive: true, force: true });
  }
}
