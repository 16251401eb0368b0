// What the render workers (render.js) are given to draw, and how: the address of a lesson page as
// the grader opens it, the order of a page's scenes, the job that draws a page with shaders of its
// own (a hand-in's, or the solution's with known mistakes made) on the kit page, the text a
// student's shader errors count their lines in, what a step that failed twice says, and the queue
// that shares work out among the workers.
import { pageUrl } from '../../infra/open-page.js';
import { PageTimeout } from '../../infra/timeout.js';
import { compiles } from '../../lesson/capture.js';

/** The URL of a lesson page as the grader opens it: the scene file's size, no panel, English. */
export function lessonUrl(base, page, size) {
  return pageUrl(base, page, { size, ui: '0', lang: 'en' });
}

// The keys whose change makes the page load a file (a mesh to parse, an image to decode and
// upload): scenes sharing them are drawn one after the other.
const ASSET_KEYS = ['mesh', 'texture', 'normalMap', 'envMap'];

/** Indices of `scenes` in drawing order: grouped by their assets, in file order otherwise. */
export function drawingOrder(scenes) {
  const groups = new Map();
  scenes.forEach((scene, i) => {
    const key = ASSET_KEYS.map((k) => scene.params?.[k] ?? '').join('\n');
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(i);
  });
  return [...groups.values()].flat();
}

/** What a step that failed twice says: the scene's result, and the row's reason. */
export function troubleText(error) {
  if (error instanceof PageTimeout) return 'timed out twice — check this hand-in by hand';
  return `render failed twice (${String(error?.message ?? error).split('\n')[0]}) — check this hand-in by hand`;
}

/**
 * An HTML text holding only the two shader tags, each tag's text beginning at the line where
 * the student's begins (`tagLines`): lab.setShaders counts lab.shaderErrors' lines in it, so the
 * errors come at the student's lines and the student's file itself never enters the page.
 */
export function lineMap({ vertex, fragment }) {
  const lines = Array.from({ length: Math.max(vertex, fragment) }, () => '');
  lines[vertex - 1] += '<script type="x-shader/x-vertex" id="vertexShader">';
  lines[fragment - 1] += '<script type="x-shader/x-fragment" id="fragmentShader">';
  return lines.join('\n');
}

/**
 * The job that draws a lesson page with shaders of its own (a hand-in's, or the solution's with
 * known mistakes made) on the kit page at `kitUrl`: `html` is what lab.shaderErrors counts lines
 * in, `composedFile` the page loaded where the kit page has no lab.setShaders, `lineDelta` what
 * its lines are off from the student's file; `lint: false` when no one reads its warnings.
 */
export function handinJob({ page, kitUrl, shaders, html, composedFile, lineDelta = { vertex: 0, fragment: 0 }, lint = true }) {
  return { kind: 'handin', page, kitUrl, shaders, html, composedFile, lineDelta, lint };
}

/**
 * Draws `job` (handinJob) on `scenes` with `worker`, skipping the scenes when its shaders do not
 * compile; `each` and `ordered` as renderPage's.
 */
export function drawHandin(worker, job, scenes, { each, ordered } = {}) {
  return worker.renderPage(job, scenes, { stop: (c) => !compiles(c) || Boolean(c.failure), each, ordered });
}

/** Runs `work(item, index, worker)` over items, each worker taking the next item when it is free. */
export async function runWorkers(items, workers, work) {
  let next = 0;
  await Promise.all(
    workers.map(async (worker) => {
      while (next < items.length) {
        const i = next++;
        await work(items[i], i, worker);
      }
    }),
  );
}
