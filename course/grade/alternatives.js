// The sets a page cannot tell from the set the diagnosis names (the grader's README, "Diagnosis":
// "… or …"): each member's look-alikes in its place (entries whose own renders match the member's
// on every scene within the grading metric), and the sets the catalogue declares draw the same
// (EQUIVALENT). Naming one of them alone would be a guess.
import { compareImages } from '../../lesson/metric.js';
import { canCombine, equivalentSets } from '../mistakes/catalogue.js';
import { l1 } from './likeness.js';

// Look-alikes first differ by less than this mean per channel and pixel, then pass the metric.
const SAME_L1 = 0.05;

// Look-alikes: entries whose own renders match a member's on every scene within the metric, and
// the sets the catalogue declares draw what a set does.
export function alternativesOf(found, pool) {
  const keyOf = (a) =>
    a
      .map((m) => m.id)
      .sort()
      .join('+');
  const seen = new Set();
  return found.flatMap((set) => alternativesOfOne(set, pool)).filter((a) => !seen.has(keyOf(a)) && seen.add(keyOf(a)));
}

function alternativesOfOne(set, pool) {
  const options = set.map((entry) => {
    const own = pool.find((s) => s.entry === entry);
    const names = Object.keys(own.images);
    const near = (s) =>
      names.every(
        (n) => l1(own.images[n].data, s.images[n].data, own.images[n].width, own.images[n].height) < SAME_L1 * own.images[n].data.length,
      );
    const same = pool.filter((s) => s.entry !== entry && near(s) && names.every((n) => compareImages(own.images[n], s.images[n]).pass));
    return [entry, ...same.map((s) => s.entry)];
  });
  // Two members may share a look-alike (l not normalised and 1/r draw alike where the highlight
  // hides h): a set naming one entry twice is no set.
  const sets = options
    .reduce((acc, opts) => acc.flatMap((a) => opts.filter((o) => !a.includes(o)).map((o) => [...a, o])), [[]])
    .filter((a, i) => i === 0 || (a.length === set.length && canCombine(a)))
    .slice(0, 4);
  // And each set the catalogue declares draws the same (EQUIVALENT), of entries drawn on the page.
  const byId = new Map(pool.map((s) => [s.entry.id, s.entry]));
  const equivalents = sets
    .flatMap((a) => equivalentSets(a.map((m) => m.id)))
    .filter((ids) => ids.every((id) => byId.has(id)))
    .map((ids) => ids.map((id) => byId.get(id)))
    .filter((a) => canCombine(a));
  return [...sets, ...equivalents];
}
