// One greedy run of the explain-away search (explain.js): from a set (the empty one, or the entry
// a second start takes), a step at a time, each step's candidates ranked without drawing
// (candidates.js: the predicted first, then by scenes, then by direction where those stall),
// drawn with the set, the closest kept. A step must take the distance from the student's renders
// down by IMPROVE at least and leave no scene further from them, or the run stops (a first step
// short of it is taken on trial, kept if the next reaches IMPROVE²); it stops too once the set's
// renders pass against the student's, at most MAX_SET entries.
// Pure: drawing a set is the caller's `drawSet`.
import { compareImages } from '../../lesson/metric.js';
import { canCombine } from '../mistakes/catalogue.js';
import { candidates, aligned, MAX_SET, IMPROVE } from './candidates.js';
import { l1, sceneDistances, sum, noWorse } from './likeness.js';

/** Entries drawn by the direction of their change when a step stalls. */
export const ALIGNED = 2;

/**
 * grow({ from: { set, images }, pool: [{ entry, images, fails }], reference, student, drawSet,
 * explained(images) -> whether a set's renders explain the page }) -> { set, images, drawn }: the
 * set the run stops at (`from` itself when no step is taken).
 */
export async function grow({ from, pool, reference, student, drawSet, explained = () => false }) {
  const names = Object.keys(student);
  let { set, images } = from;
  let scenesNow = sceneDistances(images, student, names);
  let current = sum(scenesNow);
  let drawn = 0;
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
    // Once a set drawn takes the step and passes against the student's renders on every scene, the
    // search would end on it: the predicted further down are not drawn (one closer still would be
    // a set that passes as well, and naming either is refine's, which draws the look-alikes).
    let passed = false;
    // A candidate that will not do is told so soonest where the set is still furthest from the page.
    const worstFirst = names
      .map((n, i) => [n, scenesNow[i]])
      .sort((a, b) => b[1] - a[1])
      .map(([n]) => n);
    const draw = async ({ s, add }) => {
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
      if (!got) return;
      const per = sceneDistances(got, student, names);
      const d = sum(per);
      if (noWorse(per, scenesNow, student, names) && !(best[add.length]?.d <= d)) {
        best[add.length] = { entries, images: got, d, per };
        passed ||= d <= goal && same(got);
      }
    };
    const pick = (limit) => {
      const [one, two] = [best[1], best[2]].map((b) => (b && b.d <= limit ? b : null));
      return one && two ? (two.d < IMPROVE * one.d ? two : one) : (one ?? two);
    };
    // The predicted first; the entries failing just the scenes left only when none of those
    // takes the step. A step that stalls still, on a set that does not explain the page yet,
    // looks again at the entries whose change points the way the page still differs (changes
    // that overlap the set's are mispredicted in size by their sum, less in direction).
    for (const c of ranked) if (!c.byScenes && !passed) await draw(c);
    if (!pick(goal)) for (const c of ranked) if (c.byScenes) await draw(c);
    if (set.length && !pick(goal) && !explained(images)) {
      const skip = new Set(ranked.filter((c) => c.add.length === 1).map((c) => c.s));
      for (const c of aligned({ images, open, reference, student, names, skip, count: ALIGNED })) await draw(c);
    }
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
      trial = { set, images, current };
    }
    ({ entries: set, images, d: current, per: scenesNow } = chosen);
  }
  // A trial the loop ended on unconfirmed (no room left) is undone, unless its set passes.
  if (trial && !same(images)) ({ set, images } = trial);
  return { set, images, drawn };
}
