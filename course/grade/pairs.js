// A start from a pair, where the explain-away search (grow.js) takes no first step: two changes to
// one quantity (the view vector reversed and the normal transformed as a point, both turning the
// reflection vector) can each leave some scene further from the student's renders than the
// solution's, so neither is a step, while the two together draw the page. Their sum predicts them
// poorly (a cube-map lookup is no linear function of the vector), nor does the direction of their
// changes rank them, so the pairs are drawn: of the POOL entries closest to the student's renders
// that fail every scene the page fails (each member changes what the page changes everywhere it
// does), every pair that can be made.
import { canCombine } from '../mistakes/catalogue.js';
import { l1, mapOf, sceneDistances, sum, noWorse } from './likeness.js';
import { IMPROVE } from './candidates.js';

/** Entries the pairs are formed from. */
export const POOL = 4;

/**
 * pairStart({ pool: [{ entry, images, fails }], reference, student, failing: Set, drawSet }) ->
 * Promise<{ start: { set, images } | null, drawn }>: the closest pair drawn that comes to IMPROVE²
 * of the solution's distance (two steps' worth) and leaves no scene further.
 */
export async function pairStart({ pool, reference, student, failing, drawSet }) {
  const names = Object.keys(student);
  const before = sceneDistances(reference, student, names);
  const goal = IMPROVE * IMPROVE * sum(before);
  const near = pool
    .filter((s) => !mapOf(s, reference) && [...failing].every((n) => s.fails?.has(n)))
    .map((s) => ({ s, d: sum(sceneDistances(s.images, student, names)) }))
    .sort((a, b) => a.d - b.d)
    .slice(0, POOL)
    .map(({ s }) => s);
  let best = null;
  let drawn = 0;
  for (let i = 0; i < near.length; i++)
    for (let j = i + 1; j < near.length; j++) {
      const set = [near[i].entry, near[j].entry];
      if (!canCombine(set)) continue;
      // Its drawing stops at the first scene that rules it out (further than the solution's, or
      // the distance so far past the goal or the closest pair drawn).
      let sofar = 0;
      const keep = (name, image) => {
        const d = l1(image.data, student[name].data, student[name].width, student[name].height);
        sofar += d;
        return sofar <= goal && !(best?.d <= sofar) && noWorse([d], [before[names.indexOf(name)]], student, [name]);
      };
      const images = await drawSet(set, { keep });
      drawn++;
      if (!images) continue;
      const per = sceneDistances(images, student, names);
      const d = sum(per);
      if (d <= goal && noWorse(per, before, student, names) && !(best?.d <= d)) best = { set, images, d };
    }
  return { start: best && { set: best.set, images: best.images }, drawn };
}
