// Reference images: each scene rendered from the solution pages at the repository root, by the
// same render workers as the hand-ins (one warm page per lesson, a scene per lab.reset), so a
// correct hand-in matches to the byte. The grader renders them at the start of every run; the
// kit builder renders the public scenes into the kit, for the hand-in page's self-check.
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { decodePng } from '../../infra/png.js';
import { describeShaderError } from '../../lesson/capture.js';
import { lessonUrl, runWorkers } from './render-jobs.js';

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
