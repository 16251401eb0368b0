// Naming the mistakes of a failing page (the grader's README, "Diagnosis"): every entry of the
// catalogue of known mistakes is drawn once per grading run on every grading
// scene of its page, by the render workers and on the pages the hand-ins are drawn on: when a page
// of its lesson first fails (a class that passes draws none), or all at once for the kit's
// signatures (render()). A failing page's renders are then explained by a set of up to four
// entries (explainPage), each set drawn at most once per run (cached). A page that
// passes every scene is never compared: a correct page is never given a mistake. A grading run
// that can be started again records each drawing as it is made (openDrawings), so the run started
// again after a cut takes them instead of drawing the catalogue once more.
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { compareImages } from '../../lesson/metric.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';
import { decodePng } from '../../infra/png.js';
import { DRAWN, MISTAKES, withMistakes } from '../mistakes/catalogue.js';
import { drawHandin, handinJob, runWorkers } from './render.js';
import { explainPage } from './explain.js';
import { describeRemainder, remainderText, remainderWhere } from './remainder.js';

const restOf = (rest) =>
  rest && {
    ...rest,
    text: { en: remainderText(rest, 'en'), es: remainderText(rest, 'es') },
    where: { en: remainderWhere(rest, 'en'), es: remainderWhere(rest, 'es') },
  };
// A set's members in the catalogue's order, so a set reads the same however it was found.
const inOrder = (set) => [...set].sort((a, b) => MISTAKES.indexOf(a) - MISTAKES.indexOf(b));
const brief = ({ id, name, what, inspect }) => ({ id, name, what, inspect });
const keyOf = (entries) =>
  entries
    .map((m) => m.id)
    .sort()
    .join('+');

/**
 * createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl, drawings }) -> { render(workers),
 * drawn(), diagnose({ page, scenes, images, worker, job }), stats: { entries, sets, entryRenders,
 * setRenders, opaqueRenders, renderSeconds (the catalogue's drawing, wall clock), recorded (drawings
 * taken from `drawings`) } }. `kitUrl(page)` is the page a hand-in is drawn on; `references` grade()'s
 * ({ page: { scene: { image } } }); `work` a folder for composed pages; `drawings` (openDrawings(),
 * or null) where each drawing is recorded as it is made and looked up before it is made.
 */
export function createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl, drawings = null }) {
  const dir = path.join(work, 'mistakes');
  const drawn = new Map(); // keyOf(entries) -> Promise of { fails: Set, images: { scene: image } } | null
  const stats = { entries: 0, sets: 0, entryRenders: 0, setRenders: 0, opaqueRenders: 0, renderSeconds: 0, recorded: 0 };

  // The PNGs of `entries` made together, on every scene of `list`, or null when they do not all draw.
  async function renderPngs(worker, entries, list) {
    const page = entries[0].page;
    const html = withMistakes(solution[page], entries);
    const sources = shaderSources(html);
    const composedFile = path.join(dir, `${keyOf(entries)}.html`);
    fs.mkdirSync(dir, { recursive: true });
    fs.writeFileSync(composedFile, replaceShaders(kit[page], sources));
    const job = handinJob({
      page,
      kitUrl: kitUrl(page),
      shaders: { vertex: sources.vertexShader, fragment: sources.fragmentShader },
      html,
      composedFile,
    });
    const rendered = await drawHandin(worker, job, list);
    stats[entries.length === 1 ? 'entryRenders' : 'setRenders'] += rendered.scenes.filter(Boolean).length;
    if (!rendered.compile || rendered.scenes.length < list.length || rendered.scenes.some((s) => !s?.png)) return null;
    return rendered.scenes.map((s) => s.png);
  }

  // Draws `entries` made together on every scene of their page, or takes the drawing a cut run
  // of the same grading recorded; records a drawing made whole.
  async function draw(worker, entries) {
    const page = entries[0].page;
    const list = scenes.pages[lessonKey(page)];
    const names = list.map((s) => s.name);
    const key = keyOf(entries);
    let pngs = drawings?.find(key, names) ?? null;
    if (pngs) stats.recorded++;
    else {
      pngs = await renderPngs(worker, entries, list);
      if (pngs) drawings?.save(key, names, pngs);
    }
    if (!pngs) return null;
    const images = {};
    const fails = new Set();
    for (const [i, scene] of list.entries()) {
      images[scene.name] = decodePng(pngs[i]);
      if (!compareImages(references[page][scene.name].image, images[scene.name]).pass) fails.add(scene.name);
    }
    return { fails, images };
  }

  // The drawing of `entries`, started on `worker` the first time it is asked for.
  function drawing(entries, worker) {
    const key = keyOf(entries);
    if (!drawn.has(key)) {
      stats[entries.length === 1 ? 'entries' : 'sets']++;
      const started = Date.now();
      drawn.set(
        key,
        draw(worker, entries).finally(() => {
          if (entries.length === 1) stats.renderSeconds += (Date.now() - started) / 1000;
        }),
      );
    }
    return drawn.get(key);
  }
  const entriesOf = (page) => DRAWN.filter((m) => m.page === page);

  // The student's page (its render job) drawn again with every alpha read as 1, or null.
  async function opaqueImages(worker, job, page) {
    const list = scenes.pages[lessonKey(page)];
    const rendered = await drawHandin(worker, { ...job, opaque: true }, list);
    stats.opaqueRenders += rendered.scenes.filter(Boolean).length;
    if (!rendered.compile || rendered.scenes.length < list.length || rendered.scenes.some((s) => !s?.png)) return null;
    return Object.fromEntries(list.map((scene, i) => [scene.name, decodePng(rendered.scenes[i].png)]));
  }

  return {
    stats,
    /** Draws every entry of the catalogue on the lessons graded, spread over `workers`. */
    async render(workers) {
      const list = DRAWN.filter((m) => lessons.includes(m.page));
      await runWorkers(list, workers, (m, _, worker) => drawing([m], worker));
    },
    /** After render(): [{ mistake, fails: Set, images: { scene: image } }] of the entries that drew (the kit's signatures). */
    async drawn() {
      const list = DRAWN.filter((m) => drawn.has(m.id));
      const results = await Promise.all(list.map((m) => drawn.get(m.id)));
      return list.map((mistake, i) => ({ mistake, ...results[i] })).filter((d) => d.images);
    },
    /**
     * The diagnosis of one graded page, or null when there is none to make (it passes, does not
     * compile, or a scene was not compared): { scenes: failing scene names, matches: [[{ id, name,
     * what, inspect }, ...]] (the set named, and its look-alikes in its place; [] when none), partial (the
     * set explains part of the difference), rest (what else differs, describeRemainder), residual }.
     * `scenes` are gradePage's scene results, `images` the student's decoded renders by scene name,
     * `job` the render job they were drawn by (handinJob): a page whose alpha masks its renders is
     * drawn again by it with every alpha read as 1, and explained on that too.
     */
    async diagnose({ page, scenes: results, images, worker, job }) {
      if (results.every((s) => s.pass) || results.some((s) => !images[s.name])) return null;
      const failing = new Set(results.filter((s) => !s.pass).map((s) => s.name));
      const entries = entriesOf(page);
      // One after the other: a worker draws one page at a time.
      const singles = [];
      for (const entry of entries) singles.push({ entry, ...(await drawing([entry], worker)) });
      const reference = Object.fromEntries(Object.entries(references[page]).map(([n, r]) => [n, r.image]));
      const found = await explainPage({
        reference,
        student: images,
        failing,
        singles,
        drawSet: async (set) => (await drawing(set, worker))?.images ?? null,
        opaque: job && (() => opaqueImages(worker, job, page)),
      });
      const named = found.verdict !== 'none';
      return {
        scenes: results.filter((s) => !s.pass).map((s) => s.name),
        matches: named ? found.alternatives.map((set) => inOrder(set).map(brief)) : [],
        partial: found.verdict === 'part',
        rest:
          found.verdict === 'explained'
            ? null
            : restOf(describeRemainder({ page, images: named ? found.images : reference, student: found.seen ?? images })),
        residual: found.residual,
        difference: found.difference,
        drawn: found.drawn,
      };
    },
  };
}
