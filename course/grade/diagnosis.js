// Naming the mistakes of a failing page (the grader's README, "Diagnosis"): the catalogue of known
// mistakes drawn on the pages the hand-ins are drawn on (set-drawings.js: each drawing once a run,
// the catalogue when a page of its lesson first fails, so a class that passes draws none; all at
// once for the kit's signatures, render()), and a failing page's renders explained by a set of up
// to four entries (explainPage). A page that passes every scene is never compared: a correct page
// is never given a mistake.
import { DRAWN, MISTAKES } from '../mistakes/catalogue.js';
import { runWorkers } from './render-jobs.js';
import { explainPage } from './explain.js';
import { describeRemainder, remainderText, remainderWhere } from './remainder.js';
import { createSetDrawings } from './set-drawings.js';

export { DiagnosisTrouble } from './set-drawings.js';

const restOf = (rest) =>
  rest && {
    ...rest,
    text: { en: remainderText(rest, 'en'), es: remainderText(rest, 'es') },
    where: { en: remainderWhere(rest, 'en'), es: remainderWhere(rest, 'es') },
  };
// A set's members in the catalogue's order, so a set reads the same however it was found.
const inOrder = (set) => [...set].sort((a, b) => MISTAKES.indexOf(a) - MISTAKES.indexOf(b));
const brief = ({ id, name, what, inspect }) => ({ id, name, what, inspect });

/**
 * createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl, drawings }) -> { render(workers),
 * drawn(), diagnose({ page, scenes, images, worker, job }), stats: { entries, sets, entryRenders,
 * setRenders, opaqueRenders, renderSeconds (the catalogue's drawing, wall clock), waitSeconds (a worker
 * waiting for a drawing another is making), recorded (drawings
 * taken from `drawings`) } }. `kitUrl(page)` is the page a hand-in is drawn on; `references` grade()'s
 * ({ page: { scene: { image } } }); `work` a folder for composed pages; `drawings` (openDrawings(),
 * or null) where each drawing is recorded as it is made and looked up before it is made.
 */
export function createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl, drawings = null }) {
  const { stats, request, catalogue, opaqueImages, drawnEntries } = createSetDrawings({
    solution,
    kit,
    scenes,
    references,
    work,
    kitUrl,
    drawings,
  });

  return {
    stats,
    /** Draws every entry of the catalogue on the lessons graded, spread over `workers`. */
    async render(workers) {
      const list = DRAWN.filter((m) => lessons.includes(m.page));
      await runWorkers(list, workers, (m, _, worker) => request([m], worker));
    },
    /** After render(): [{ mistake, fails: Set, images: { scene: image } }] of the entries that drew (the kit's signatures). */
    async drawn() {
      return drawnEntries();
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
      const singles = await catalogue(page, worker);
      const reference = Object.fromEntries(Object.entries(references[page]).map(([n, r]) => [n, r.image]));
      const found = await explainPage({
        reference,
        student: images,
        failing,
        singles,
        drawSet: (set, { keep, first } = {}) => request(set, worker, keep, first),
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
