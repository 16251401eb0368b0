// Which set of known mistakes explains a failing page (the grader's README, "Diagnosis"):
// greedy explain-away. Every entry of the page's lesson is drawn once per run; a set grows one
// entry at a time (or two: an output mistake, whose render is a function of the solution's, with
// any other), its candidates ranked without drawing (candidates.js), drawn with the set, the
// closest kept. A step must take the distance from the student's renders down by IMPROVE at
// least, and leave no scene further from them, or the search stops (a first step short of it is
// taken on trial, kept if the next reaches IMPROVE²); it stops too once the set's renders pass
// against the student's, at most MAX_SET entries. Then each member must be needed, and the sets
// that may stand in for a part of it are drawn and judged too (refine); the best are named when
// they explain the student's renders (explains()), or as a part with what else differs, or not at
// all. A page whose alpha masks its renders is named that, and searched again on its colour.
// Pure: images in, decisions out; drawing a set is the caller's `drawSet`.
import { compareImages, PIXEL_THRESHOLD } from '../../lesson/metric.js';
import { canCombine } from '../mistakes/catalogue.js';
import { refine, alternativesOf, CONFIRM } from './refine.js';
import { candidates, MAX_SET, IMPROVE } from './candidates.js';
import { l1, sceneDistances, sum, noWorse, residuals, explains, total, isPart, blank, blankScene, masked, reachable } from './likeness.js';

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
  let set = [];
  let images = reference;
  let scenesNow = sceneDistances(reference, student, names);
  let current = sum(scenesNow);
  let drawn = 0;
  const pool = singles.filter((s) => s.images);
  const difference = residuals(reference, student, names);
  // A set that explains the page but still fails a scene against the student's goes on: a small
  // mistake (n·l on a bumpy surface's specular) can hide in what "explained" allows for.
  const same = (imgs) => names.every((n) => compareImages(imgs[n], student[n]).pass);
  // A step that comes closer by less than IMPROVE is taken on trial when the first step stalls:
  // changes that overlap (three changes to the reflection vector) can leave each entry alone
  // short of the step while two together go far. The next step must then reach IMPROVE² of the
  // distance before the trial, what two steps would, or the trial is undone and nothing is found;
  // every step but the last still adds an entry, so the bound on steps holds.
  let trial = null;
  while (set.length < MAX_SET && !(set.length && same(images))) {
    const goal = trial ? IMPROVE * IMPROVE * trial.current : IMPROVE * current;
    const open = pool.filter((s) => !set.includes(s.entry) && canCombine([...set, s.entry]));
    const ranked = candidates({ set, images, open, reference, student, names });
    // The closest of each size: two entries at once are taken only where they come closer than
    // the best one alone by IMPROVE again (an entry the other hides adds nothing to name).
    const best = {};
    // A candidate that will not do is told so soonest where the set is still furthest from the page.
    const worstFirst = names
      .map((n, i) => [n, scenesNow[i]])
      .sort((a, b) => b[1] - a[1])
      .map(([n]) => n);
    for (const { s, add } of ranked) {
      const entries = [...set, ...add];
      const fresh = entries.length > 1;
      // Whether the set can still be kept, told each scene as it is drawn (the drawer may stop at
      // the first that says no): a scene further from the student's, or the distance so far past
      // what a step must reach or past the closest of its size, rules it out whatever the rest.
      let sofar = 0;
      const keep = (name, image) => {
        const d = l1(image.data, student[name].data, student[name].width, student[name].height);
        sofar += d;
        const near = sofar <= goal && !(best[add.length]?.d <= sofar);
        return near && noWorse([d], [scenesNow[names.indexOf(name)]], student, [name]);
      };
      const got = fresh ? await drawSet(entries, { keep, first: worstFirst }) : s.images;
      if (fresh) drawn++;
      if (!got) continue;
      const per = sceneDistances(got, student, names);
      const d = sum(per);
      if (noWorse(per, scenesNow, student, names) && !(best[add.length]?.d <= d)) best[add.length] = { entries, images: got, d, per };
    }
    const pick = (limit) => {
      const [one, two] = [best[1], best[2]].map((b) => (b && b.d <= limit ? b : null));
      return one && two ? (two.d < IMPROVE * one.d ? two : one) : (one ?? two);
    };
    let chosen = pick(goal);
    if (chosen) trial = null;
    else if (trial) {
      ({ set, images } = trial);
      break;
    } else {
      // A stall at the first step: the catalogue's entry that comes closest, if closer at all.
      // Only there, where each entry's distance is known without drawing: a later candidate's
      // drawing stops once it cannot reach the step, and drawing it on would cost every page.
      chosen = !set.length && best[1]?.d < current ? best[1] : null;
      if (!chosen) break;
      trial = { set, images, current, scenesNow };
    }
    ({ entries: set, images, d: current, per: scenesNow } = chosen);
  }
  // A trial the loop ended on unconfirmed (no room left) is undone, unless its set passes.
  if (trial && !same(images)) ({ set, images } = trial);
  if (!set.length) return { set, alternatives: [], options: [], verdict: 'none', residual: difference, difference, drawn, images };
  const judge = (members, imgs) => verdictOf({ members, imgs, student, reference, difference, failing, failingNames, pool });
  const reach = reachable({ student, difference, failing });
  const refined = await refine({ set, images, student, reference, pool, draw: drawSet, judge, reach });
  drawn += refined.drawn;
  const [chosen] = refined.options;
  const options = refined.options.map((o) => o.set);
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
