// A render worker: one browser (a browser slot) with one warm page per lesson. A
// page is loaded once; each scene is drawn on it through lab.reset() (every key back to the
// page's defaults, then the scene's), and the next hand-in only swaps the shader
// text of the pristine page (the reference page where it is the kit page but for its shaders,
// as the grading run decides; else the kit page) through lab.setShaders(), so no student
// JavaScript ever runs and nothing is reloaded. A page without lab.setShaders gets the composed
// page loaded afresh once per hand-in instead.
//
// Time limits. A step that runs a student's shaders (setShaders, a scene) gets `timeoutMs`. A
// step that times out, crashes or loses its WebGL context restarts the browser (a hung GPU
// process dies with it) and is tried once more on the fresh browser, from a freshly opened page,
// with RETRY_FACTOR times as much; only then does it count, as `trouble`, never as a plain
// render. Opening a pristine page (the solution, or the kit with its own shaders) runs nothing
// of the student's and cannot hang on it, so it gets at least PRISTINE_OPEN_MS: on a busy machine
// a cold start (browser, three.js, meshes) was measured at 24 s.
import { openLabPage, pngBytes } from '../../infra/open-page.js';
import { createBrowserSlot } from './browser-pool.js';
import { lessonUrl, drawingOrder, troubleText } from './render-jobs.js';

export const RETRY_FACTOR = 3;
export const PRISTINE_OPEN_MS = 120_000;

/** The in-page report of one capture, without the PNG: what the grader keeps of a compile. */
const report = (r) => ({
  errors: r.errors,
  pageErrors: r.pageErrors,
  shaderErrors: r.shaderErrors,
  warnings: r.warnings,
  compiled: r.compiled,
  failure: r.failure,
  contextLost: r.contextLost,
  renderer: r.renderer,
});

/**
 * createRenderWorker({ server, size, timeoutMs, launch, id, swapShaders }) -> { renderPage(job,
 * scenes), stats, restarts, closePages(), close() }. `server` is the grade server
 * (startGradeServer's), `id` names this worker's mount there; `swapShaders: false` loads the
 * composed page for every hand-in even where the page has lab.setShaders (the path for pages
 * without it, which the tests take this way).
 */
export function createRenderWorker({ server, size, timeoutMs, launch, id = 'w1', swapShaders = true }) {
  const slot = createBrowserSlot(launch ? { launch } : {});
  const long = timeoutMs * RETRY_FACTOR;
  const pristine = Math.max(long, PRISTINE_OPEN_MS);
  const pages = new Map(); // url -> { generation, opened }
  const stats = { renders: 0, opens: 0, retries: 0 };
  // The page in front of the context's window. Only the front page gets animation frames at
  // the display rate; the others get about one a second (figures in the grader's README, "Render
  // workers"), and every scene waits for a frame.
  let front = null;
  async function toFront(opened) {
    if (front === opened) return opened;
    await opened.page.bringToFront();
    front = opened;
    return opened;
  }

  async function open(url, budget) {
    const known = pages.get(url);
    if (known && known.generation === slot.generation && !known.opened.page.isClosed()) return toFront(known.opened);
    // In the context every page of this browser shares (infra/open-page.js labContext): three.js
    // and the meshes are fetched and compiled once per browser, not once per lesson page.
    const opened = await openLabPage(await slot.browser(), url, { timeout: budget, consoleErrors: false });
    pages.set(url, { generation: slot.generation, opened });
    stats.opens++;
    front = opened; // a new tab opens in front
    return opened;
  }

  async function drop(url) {
    const known = pages.get(url);
    pages.delete(url);
    await known?.opened.close();
  }

  // Runs one step; a timeout, a crash or a lost context restarts the browser and fails the step.
  async function attempt(step) {
    try {
      const value = await step();
      if (value?.contextLost) throw new Error('the WebGL context was lost');
      return { ok: true, value };
    } catch (error) {
      pages.clear();
      await slot.restart();
      return { ok: false, error };
    }
  }

  // The three ways a page gets ready: the solution page as it is, the kit page with the student's
  // shaders swapped in, or (no lab.setShaders) the composed page loaded afresh.
  let swapSupported = swapShaders ? null : false; // else learnt from the first kit page opened
  const flipped = new Set(); // pages whose next pass goes backwards
  const preparers = {
    async reference(job) {
      return report((await open(job.url, pristine)).first);
    },
    async handin(job, budget) {
      if (swapSupported !== false) {
        const kit = await open(job.kitUrl, pristine);
        swapSupported = kit.first.api.setShaders;
        // The scenes' snapshots draw next, so the frame after the compile is left out; the
        // warnings are looked for where the job reads them (a hand-in's, not a known mistake's).
        const shaders = { ...job.shaders, html: job.html, draw: false, lint: job.lint !== false };
        if (swapSupported) return report(await kit.capture({ shaders, snapshot: false }, budget));
        await drop(job.kitUrl);
      }
      // Fallback: the composed page at this worker's own address, reloaded for every hand-in.
      const url = lessonUrl(`${server.url}/${id}`, job.page, size);
      await drop(url);
      server.mount(id, { [job.page]: job.composedFile });
      // A cold start and the student's shaders in one step: the start's time on top of theirs.
      const r = report((await open(url, pristine + budget)).first);
      // Its lines count in the composed page; the student's file has its tags elsewhere.
      r.shaderErrors = r.shaderErrors.map((e) => ({ ...e, line: e.line === null ? null : e.line + (job.lineDelta[e.stage] ?? 0) }));
      return r;
    },
  };
  const pageOf = (job) =>
    job.kind === 'reference' ? job.url : swapSupported ? job.kitUrl : lessonUrl(`${server.url}/${id}`, job.page, size);

  async function scene(job, params, budget) {
    const r = await (await toFront(pages.get(pageOf(job)).opened)).capture({ params, opaque: Boolean(job.opaque) }, budget);
    stats.renders++;
    return { ...report(r), png: r.png ? pngBytes(r.png) : null };
  }

  return {
    stats,
    get restarts() {
      return slot.restarts;
    },
    /**
     * Renders `scenes` ([{ name, params }]) of one page. job: { kind: 'reference', url } or
     * { kind: 'handin', page, kitUrl, shaders: { vertex, fragment }, html (what shaderErrors count
     * lines in), composedFile, lineDelta, opaque (each scene's PNG with every alpha read as 1) }. `stop(compile)` says whether to skip the scenes (the
     * shaders do not compile). Resolves to { compile, scenes, trouble }: scenes[i] is scenes[i]'s
     * { png, errors, pageErrors, failure, ... }, or { trouble } for the step that failed twice
     * (the first scene when the page could not be got ready), or missing after it. `each(i, scene)`,
     * after each scene drawn, may answer false to draw no more (the diagnosis's drawings stop once
     * a set cannot be chosen): the scenes not drawn are missing then. `ordered`: in the order given.
     */
    async renderPage(job, scenes, { stop = () => false, each = () => true, ordered = false } = {}) {
      const prepare = preparers[job.kind];
      const result = { compile: null, scenes: [], trouble: null };
      let ready = await attempt(() => prepare(job, timeoutMs));
      if (!ready.ok) {
        stats.retries++;
        ready = await attempt(() => prepare(job, long));
      }
      if (!ready.ok) {
        result.trouble = troubleText(ready.error);
        result.scenes[0] = { trouble: result.trouble };
        return result;
      }
      result.compile = ready.value;
      if (stop(ready.value)) return result;
      // Scenes sharing a mesh and textures follow each other, and every other pass over a page
      // goes backwards, so it starts where the last one ended: fewer files to load. The order
      // changes no pixel (lab.reset restores every key; the grader's README, "Render workers",
      // has the check; the grading tests compare the control's bytes with the references).
      const order = ordered ? scenes.map((_, i) => i) : drawingOrder(scenes);
      if (!ordered) {
        if (flipped.has(pageOf(job))) order.reverse();
        flipped.has(pageOf(job)) ? flipped.delete(pageOf(job)) : flipped.add(pageOf(job));
      }
      for (const i of order) {
        const { params } = scenes[i];
        let r = await attempt(() => scene(job, params, timeoutMs));
        if (!r.ok) {
          stats.retries++;
          r = await attempt(async () => {
            await prepare(job, long);
            return scene(job, params, long);
          });
        }
        if (!r.ok) {
          result.trouble = troubleText(r.error);
          result.scenes[i] = { trouble: result.trouble };
          break;
        }
        result.scenes[i] = r.value;
        if (each(i, r.value) === false) break;
      }
      return result;
    },
    /** Opens the pristine pages at `urls` ahead of use (a failure waits for the use, which retries). */
    async warm(urls) {
      for (const url of urls) await attempt(() => open(url, pristine));
    },
    /** Closes the pages (the references' once they are drawn); the browser stays. */
    async closePages() {
      const open = [...pages.values()];
      pages.clear();
      await Promise.all(open.map(({ opened }) => opened.close()));
    },
    async close() {
      pages.clear();
      await slot.close();
    },
  };
}

/** `jobs` render workers, each with a browser and a mount of its own (w1, w2, ...). */
export function createWorkers({ jobs, ...options }) {
  return Array.from({ length: Math.max(1, jobs) }, (_, i) => createRenderWorker({ ...options, id: `w${i + 1}` }));
}
