// Reference images: each scene rendered from the solution pages at the repository root, by the
// same renderer and browser as the hand-ins, so a correct hand-in can match to the byte. The
// grader renders them at the start of every run; the kit builder renders the public scenes
// into the kit for the hand-in page's self-check.
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../handin/lessons.js';
import { decodePng } from '../../tests/harness/compare.js';
import { RenderTimeout } from './browser-pool.js';
import { renderWork, sceneUrl } from './render.js';
import { createBrowserPool } from './browser-pool.js';
import { startGradeServer } from './server.js';
import { loadScenes } from './scenes.js';
import { LESSONS } from '../handin/lessons.js';

/** Runs `work(item, index)` over items, at most `jobs` at a time. */
export async function runQueue(items, jobs, work) {
  let next = 0;
  const worker = async () => {
    while (next < items.length) {
      const i = next++;
      await work(items[i], i);
    }
  };
  await Promise.all(Array.from({ length: Math.max(1, Math.min(jobs, items.length)) }, worker));
}

/**
 * Renders through the pool. A time-out comes back as { timedOut: true }, and a render that
 * failed twice (the page crashed, say) as its `failure`, never as a throw: one hand-in's
 * trouble is that scene's 0, not the end of the run.
 */
export async function renderThrough(pool, url, size) {
  try {
    return { ...(await pool.run(renderWork(url, size))), timedOut: false };
  } catch (err) {
    if (err instanceof RenderTimeout) return { png: null, errors: [], failure: 'timed out', timedOut: true };
    return { png: null, errors: [], failure: `render failed: ${err.message.split('\n')[0]}`, timedOut: false };
  }
}

/**
 * Renders every scene of `lessons` from the solution pages, mounted as /ref/ on `server`, into
 * `dir`/<page>/<scene>.png. Returns { 'phong.html': { sceneName: { file, image } } }. Throws if
 * the solution itself fails a scene: grading against a broken reference would be meaningless.
 */
export async function renderReferences({ pool, server, root, scenes, lessons, dir, jobs }) {
  server.mount('ref', Object.fromEntries(lessons.map((p) => [p, path.join(root, p)])));
  const references = Object.fromEntries(lessons.map((p) => [p, {}]));
  const todo = lessons.flatMap((page) => scenes.pages[lessonKey(page)].map((scene) => ({ page, scene })));
  await runQueue(todo, jobs, async ({ page, scene }) => {
    const r = await renderThrough(pool, sceneUrl(`${server.url}/ref`, page, scenes.size, scene.params), scenes.size);
    if (!r.png || r.errors.length) {
      throw new Error(
        `course/grade/references.js: the solution's ${page} fails scene ${scene.name}: ${r.failure ?? r.errors.join('; ')}; ` +
          'fix the solution page or the scene file',
      );
    }
    const file = path.join(dir, lessonKey(page), `${scene.name}.png`);
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, r.png);
    references[page][scene.name] = { file, image: decodePng(r.png) };
  });
  server.unmount('ref');
  return references;
}

/**
 * Renders the scenes of `sceneFiles` from the solution pages of `root` into `dir`, with a
 * browser and server of its own (the kit builder's self-check images). Returns the scene count.
 */
export async function renderReferenceSet({ root, sceneFiles, dir, jobs = 2, timeoutMs = 60_000 }) {
  const scenes = loadScenes(sceneFiles);
  const lessons = LESSONS.filter((p) => scenes.pages[lessonKey(p)]?.length);
  const server = await startGradeServer({ root });
  const pool = createBrowserPool({ timeoutMs });
  try {
    const refs = await renderReferences({ pool, server, root, scenes, lessons, dir, jobs });
    return Object.values(refs).reduce((n, page) => n + Object.keys(page).length, 0);
  } finally {
    await pool.close();
    await server.close();
  }
}
