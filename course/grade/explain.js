// Which set of known mistakes explains a failing page (the grader's README, "Diagnosis"):
// greedy explain-away. Every entry of the page's lesson is drawn once per run; a set grows one
// entry at a time (or two: an output mistake, whose render is a function of the solution's, with
// any other), each step's candidates ranked without drawing and the closest drawn kept (grow.js).
// Then each member must be needed, and the sets that may stand in for a part of it are drawn and
// judged too (refine); the best are named when they explain the student's renders (explains()),
// or as a part with what else differs, or not at all. A page on which nothing is named is searched
// once more from the next closest entry (the first may have started from a look-alike), and one
// where no first step is taken from a pair drawn together (pairs.js). A page
// whose alpha masks its renders is named that, and searched again on its colour.
// Pure: images in, decisions out; drawing a set is the caller's `drawSet`.
import { compareImages, PIXEL_THRESHOLD } from '../../lesson/metric.js';
import { refine, CONFIRM } from './refine.js';
import { alternativesOf } from './alternatives.js';
import { grow } from './grow.js';
import { pairStart } from './pairs.js';
import { sceneDistances, sum, noWorse, residuals, explains, total, isPart, blank, blankScene, masked, reachable } from './likeness.js';

export { RESIDUAL_OFF, RESIDUAL_SHARE, PASSING_FACTOR, PART_SHARE, residuals, explains, masked } from './likeness.js';

export { MAX_SET, BEAM, IMPROVE } from './candidates.js';
export { CONFIRM };

// A page whose renders are masked by its alpha: the entry that writes that alpha (its renders are
// the student's, all the renders show), then the search again on the student's colour as computed
// (`seen`, the renders with alpha read as 1), against the entries that write alpha 1, whose
// ordinary renders are their colour as computed. Null when no entry draws the student's renders.
async function explainMasked({ reference, student, failing, singles, drawSet, seen }) {
  const names = Object.keys(student);
  const difference = residuals(reference, student, names);
  const pool = singles.filter((s) => s.images);
  const maskers = pool.filter((s) => masked(s.images, reference));
  const masker = maskers.find((s) => explains(residuals(s.images, student, names), difference, failing));
  if (!masker) return null;
  const seenFailing = new Set(names.filter((n) => !compareImages(reference[n], seen[n]).pass));
  const alone = {
    set: [],
    options: [[]],
    verdict: 'none',
    residual: residuals(reference, seen, names),
    difference,
    drawn: 0,
    images: reference,
  };
  const rest = seenFailing.size
    ? await explainPage({ reference, student: seen, failing: seenFailing, singles: singles.filter((s) => !maskers.includes(s)), drawSet })
    : { ...alone, verdict: 'explained' };
  // The alpha is certain (the student's renders are its renders); the rest is what the search
  // found, when it found a set it names (else the alpha is a part, the rest said from `seen`).
  const named = rest.verdict === 'none' ? alone : rest;
  const set = [masker.entry, ...named.set];
  const verdict = rest.verdict === 'none' ? 'part' : rest.verdict;
  const options = rest.verdict === 'none' ? [set] : rest.options.map((o) => [masker.entry, ...o]);
  return { ...named, set, alternatives: alternativesOf(options, pool), options, verdict, seen };
}

/**
 * explainPage({ reference, student, failing: Set, singles: [{ entry, images, fails: Set }], drawSet(entries, { keep }) ->
 * Promise<images | null>, opaque() -> Promise<images | null> }) -> { set: [entry], alternatives:
 * [[entry]], options: [[entry]], verdict: 'explained' | 'part' | 'none', residual, difference, drawn, images, seen }.
 * `keep(scene name, image)` says whether the set can still be chosen once that scene is drawn: a
 * drawSet may stop at the first false and resolve to null (one drawing every scene, ignoring it,
 * decides the same). `options`: the sets judged best (refine), the one named first.
 * `alternatives`: the set with each member's look-alikes (entries drawing the same images) in its
 * place, then the sets the catalogue declares draw the same (EQUIVALENT). `opaque` (optional) draws the student's page again with every alpha read as 1; it is
 * asked for when the student's renders are masked(), and then `seen` is what it drew and
 * `residual`, `difference` and `images` (the set's render) are of that.
 */
export async function explainPage({ reference, student, failing, singles, drawSet, opaque }) {
  if (opaque && masked(student, reference)) {
    const seen = await opaque();
    const found = seen && (await explainMasked({ reference, student, failing, singles, drawSet, seen }));
    if (found) return found;
  }
  const names = Object.keys(student);
  const failingNames = names.filter((n) => failing.has(n));
  const pool = singles.filter((s) => s.images);
  const difference = residuals(reference, student, names);
  const judge = (members, imgs) => verdictOf({ members, imgs, student, reference, difference, failing, failingNames, pool });
  const reach = reachable({ student, difference, failing });
  let drawn = 0;
  // A greedy run from `from`, then each member needed and the stand-ins (refine): the best options.
  const search = async (from) => {
    const explained = (imgs) => explains(residuals(imgs, student, names), difference, failing);
    const grown = await grow({ from, pool, reference, student, drawSet, explained });
    drawn += grown.drawn;
    if (!grown.set.length) return null;
    const refined = await refine({ set: grown.set, images: grown.images, student, reference, pool, draw: drawSet, judge, reach });
    drawn += refined.drawn;
    return { grown: grown.set, options: refined.options };
  };
  let found = await search({ set: [], images: reference });
  // No first step at all: changes to one quantity may each fall short alone; a pair may not.
  if (!found) {
    const paired = await pairStart({ pool, reference, student, failing, drawSet });
    drawn += paired.drawn;
    if (paired.start) found = await search(paired.start);
  }
  // A page the search names nothing on is searched once more, from the next closest entry.
  if (found?.options[0].verdict === 'none') {
    const start = nextStart(found, { pool, student, reference, names });
    const again = start && (await search(start));
    if (again && again.options[0].verdict !== 'none') found = again;
  }
  if (!found)
    return { set: [], alternatives: [], options: [], verdict: 'none', residual: difference, difference, drawn, images: reference };
  const [chosen] = found.options;
  const options = found.options.map((o) => o.set);
  return {
    set: chosen.set,
    alternatives: alternativesOf(options, pool),
    options,
    verdict: chosen.verdict,
    residual: residuals(chosen.images, student, names),
    difference,
    drawn,
    images: chosen.images,
  };
}

// A second start: the closest entry to the student's renders that the set found does not hold
// (closer than the solution, no scene further), as the first step would have taken it. A page
// made dark by one mistake is close to every darkening entry (exposure left out), and the steps
// from such a look-alike find nothing the page's own mistakes add.
function nextStart(found, { pool, student, reference, names }) {
  const held = new Set([...(found?.grown ?? []), ...(found?.options[0].set ?? [])]);
  const before = sceneDistances(reference, student, names);
  const [best] = pool
    .filter((s) => !held.has(s.entry))
    .map((s) => ({ s, per: sceneDistances(s.images, student, names) }))
    .filter(({ per }) => sum(per) < sum(before) && noWorse(per, before, student, names))
    .sort((a, b) => sum(a.per) - sum(b.per));
  return found && best ? { set: [best.s.entry], images: best.s.images } : null;
}

// What a set's renders `imgs` say of the student's page: 'explained', 'part' or 'none'.
function verdictOf({ members, imgs, student, reference, difference, failing, failingNames, pool }) {
  const names = Object.keys(student);
  const residual = residuals(imgs, student, names);
  // A member of a part is named only where it shows: on CONFIRM scenes its own render fails (all
  // of them, if fewer), the set's render passes against the student's and shows the surface (else a
  // look-alike could stand in for the mistake made: no 1/r² for 1/r where both are black, the
  // lights behind; exposure left out where the page is dark for other reasons). A member drawing
  // nothing of the surface shows nowhere.
  const shows = (s) => names.filter((n) => residual[n].pass && s.fails?.has(n) && !blankScene(imgs[n].data, reference[n].data)).length;
  const confirmed = (s) => !blank(s.images, reference) && shows(s) >= Math.max(1, Math.min(CONFIRM, s.fails?.size ?? 0));
  if (total(residual, names) >= total(difference, names)) return 'none';
  if (explains(residual, difference, failing)) return 'explained';
  const part =
    isPart(residual, difference, failingNames, imgs, reference) && members.every((m) => confirmed(pool.find((s) => s.entry === m)));
  return part ? 'part' : 'none';
}

export { PIXEL_THRESHOLD };
