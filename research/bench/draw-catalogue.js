// Draws lesson pages with known mistakes (course/mistakes/) on scenes, in one browser: one page per
// lesson stays open, each candidate's shaders are swapped in with lab.setShaders and each scene
// drawn with lab.reset. Shared by the catalogue's tests and its benchmark.
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { openPage, pngBytes } from '../../infra/open-page.js';
import { decodePng } from '../../infra/png.js';
import { compiles } from '../../lesson/capture.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { lessonKey } from '../../lesson/pages.js';
import { withMistakes } from '../../course/mistakes/catalogue.js';

/**
 * drawer(lab, page, scenes) -> { references, draw(entries | html, { opaque }) -> { compiled, images } | null, close() }:
 * `references` the solution's images by scene name; draw() the page with `entries` made (or the
 * page text given), null when it does not compile; `opaque`: every alpha read as 1 (lab.snapshot's).
 */
export async function drawer(lab, page, scenes, root = REPO_ROOT) {
  const list = scenes.pages[lessonKey(page)];
  const solution = fs.readFileSync(path.join(root, page), 'utf8');
  const opened = await openPage(lab, page, { size: scenes.size, ui: '0', lang: 'en' });
  const drawScenes = async (opaque = false) => {
    const images = {};
    for (const scene of list) images[scene.name] = decodePng(pngBytes((await opened.capture({ params: scene.params, opaque })).png));
    return images;
  };
  const references = await drawScenes();
  return {
    solution,
    references,
    async draw(what, { opaque = false } = {}) {
      const html = typeof what === 'string' ? what : withMistakes(solution, what);
      const sources = shaderSources(html);
      const compiled = await opened.capture({
        shaders: { vertex: sources.vertexShader, fragment: sources.fragmentShader, html },
        snapshot: false,
      });
      if (compiled.failure || !compiles(compiled))
        return { compiled: compiled.failure ?? compiled.shaderErrors[0]?.message ?? 'does not compile', images: null };
      return { compiled: true, images: await drawScenes(opaque) };
    },
    close: () => opened.close(),
  };
}
