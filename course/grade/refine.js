// After the search has found a set (the grader's README, "Diagnosis": "Each member needed, and
// what can stand in for it"): a member whose removal leaves every scene as close to the student's
// renders is not named (a page made dark by one mistake hides others, and the search may have
// added one that changes nothing there; of a part, one the scenes it explains do not need). Then
// each set that may stand in for a part of it (the catalogue's SWAPS, by algebra, and each
// member's nearest entry in render space, alone and all at once) is drawn in its place and judged
// as the set was, and every set with the best verdict is named ("… or …", with each member's
// look-alikes and the catalogue's EQUIVALENT sets: alternatives.js): the page cannot tell them
// apart, and naming one of them alone would be a guess. Pure: drawing is the caller's `draw`.
import { compareImages } from '../../lesson/metric.js';
import { canCombine } from '../mistakes/catalogue.js';
import { swapsOf } from '../mistakes/lookalikes.js';
import { l1, noWorse, sceneDistances } from './likeness.js';

/** Drawings a failing page may cost here: members removed, then sets swapped in. */
export const MAX_NEEDED = 4;
export const MAX_SWAPS = 4;
/** A member must show on this many scenes (all its own render fails, if fewer). */
export const CONFIRM = 2;
const RANK = ['explained', 'part', 'none'];

/**
 * refine({ set, images, student, reference, pool, draw(entries, { keep, first }) -> Promise<images | null>, judge(set, images) -> verdict,
 * reach }) -> { options: [{ set, images, verdict }] (the best verdict's, the search's own set first when among them), drawn }.
 * `reach` (likeness.js reachable's): what a scene's render must be for a set to reach a verdict; a
 * drawing may stop at the first scene `keep(name, image)` says no to, and resolve to null; `first`:
 * the scenes to draw first (set-drawings.js request's).
 */
export async function refine({ set, images, student, reference, pool, draw, judge, reach = () => null }) {
  const names = Object.keys(student);
  let drawn = 0;
  // Singles are the catalogue's own drawings; the empty set is the solution's.
  const drawingOf = async (entries, budget, keep = null, first = null) => {
    if (!entries.length) return reference;
    if (entries.length === 1) return pool.find((s) => s.entry === entries[0])?.images ?? null;
    if (drawn >= budget) return null;
    drawn++;
    return keep ? draw(entries, { keep, first }) : draw(entries);
  };
  // The scenes drawn first, where a drawing is likeliest to stop: `preferred` ones, in order.
  const firstOf = (...preferred) => [...names].sort((a, b) => preferred.findIndex((p) => p(a)) - preferred.findIndex((p) => p(b)));
  const failingScene = (n) => !compareImages(reference[n], student[n]).pass;
  // A set without a member draws until it has failed, against the student's, on as many of the
  // scenes the set passes as thinMember asks of a needed member: then the member is needed (not
  // harmless to remove) and not thin, whatever the other scenes show.
  const whileUnsure = (member, withIt) => {
    const passing = new Set(names.filter((n) => compareImages(withIt[n], student[n]).pass));
    const need = Math.max(1, Math.min(CONFIRM, pool.find((s) => s.entry === member)?.fails?.size ?? 0));
    let failed = 0;
    return (name, image) => {
      if (passing.has(name) && !compareImages(image, student[name]).pass) failed++;
      return failed < need;
    };
  };
  // Removing a member is harmless when every scene the set passes against the student's still
  // passes, and (unless the set is only a part, which claims nothing of the other scenes) no other
  // scene moves further from the student's (noWorse, on those scenes only: on a passing one,
  // differences under the grading limit are not evidence).
  const unneeded = (without, withIt, part) => {
    const passing = names.map((n) => compareImages(withIt[n], student[n]).pass);
    if (names.some((n, i) => passing[i] && !compareImages(without[n], student[n]).pass)) return false;
    const rest = names.filter((_, i) => !passing[i]);
    return part || noWorse(sceneDistances(without, student, rest), sceneDistances(withIt, student, rest), student, rest);
  };
  let current = { set, images };
  let without = new Map();
  for (let changed = true; changed && current.set.length > 1;) {
    changed = false;
    without = new Map();
    const part = judge(current.set, current.images) === 'part';
    for (const m of current.set) {
      const rest = current.set.filter((x) => x !== m);
      // Where the set passes and the member's own render fails, the set without it fails first.
      const passes = (n) => compareImages(current.images[n], student[n]).pass;
      const own = pool.find((s) => s.entry === m)?.fails;
      const first = firstOf(
        (n) => passes(n) && own?.has(n),
        passes,
        () => true,
      );
      const got = await drawingOf(rest, MAX_NEEDED, whileUnsure(m, current.images), first);
      if (got) without.set(m, got);
      if (got && unneeded(got, current.images, part)) {
        current = { set: rest, images: got };
        without = new Map();
        changed = true;
        break;
      }
    }
  }
  const found = { ...current, verdict: judge(current.set, current.images) };
  // In a set of three or more, a member needed on fewer scenes than CONFIRM (of those its own
  // render fails) is fitting a corner of one image, as a part's member that shows on one scene
  // only (explain.js): the set is not named, nor a stand-in for it (one of its members would be
  // the same guess). The stand-ins below swap one member, so a pair's member fitted to one scene
  // is drawn against its nearest entry in its place; in a larger set two members can together
  // stand in for two other mistakes, which no single swap draws (exposure left out darkens a page
  // until Phong's r·v with v reversed, beside 1/r, draws what n·l off the specular beside l not
  // normalised draws), and that one scene is then all the evidence the member has.
  if (found.verdict === 'explained' && current.set.length >= 3 && thinMember(current, without, student, pool))
    return { options: [{ ...found, verdict: 'none' }], drawn };
  const options = [found];
  const byId = new Map(pool.map((s) => [s.entry.id, s.entry]));
  const budget = drawn + MAX_SWAPS;
  // Only the best verdict is named: a stand-in's drawing stops at the first scene that rules out found's.
  const asGood = reach(found.verdict);
  const tried = new Set();
  for (const ids of [...swapsOf(current.set.map((m) => m.id)), ...neighboursOf(current.set, pool)]) {
    const key = [...ids].sort().join('+');
    if (tried.has(key)) continue;
    tried.add(key);
    if (options.some((o) => o.set.length === ids.length && o.set.every((m) => ids.includes(m.id)))) continue;
    const entries = ids.map((id) => byId.get(id));
    if (entries.some((e) => !e) || !canCombine(entries)) continue;
    const got = await drawingOf(
      entries,
      budget,
      asGood,
      firstOf(failingScene, () => true),
    );
    if (got) options.push({ set: entries, images: got, verdict: judge(entries, got) });
  }
  const best = Math.min(...options.map((o) => RANK.indexOf(o.verdict)));
  return { options: options.filter((o) => RANK.indexOf(o.verdict) === best), drawn };
}

/**
 * Whether a member of `found` ({ set, images }) shows on fewer than CONFIRM scenes (or all its own
 * render fails, if fewer): scenes where the set passes against the student's renders and the set
 * without it (`without`, a Map member -> images; members not drawn without are not judged) fails.
 */
export function thinMember(found, without, student, pool) {
  const names = Object.keys(student);
  const passing = names.filter((n) => compareImages(found.images[n], student[n]).pass);
  return found.set.some((m) => {
    const w = without.get(m);
    if (!w) return false;
    const own = pool.find((s) => s.entry === m);
    const need = Math.max(1, Math.min(CONFIRM, own?.fails?.size ?? 0));
    return passing.filter((n) => !compareImages(w[n], student[n]).pass).length < need;
  });
}

// Each member's nearest entry in render space (its own renders' sampled distance to the member's
// on every scene), in the member's place, one at a time, then all at once: [ids].
const nearest = new WeakMap();
function neighboursOf(set, pool) {
  const dist = (a, b) =>
    Object.keys(a.images).reduce((d, n) => d + l1(a.images[n].data, b.images[n].data, a.images[n].width, a.images[n].height), 0);
  const singles = set.flatMap((m) => {
    const own = pool.find((s) => s.entry === m);
    if (!own?.images) return [];
    if (!nearest.has(own)) {
      const others = pool.filter((s) => s !== own && s.images).map((s) => [s, dist(own, s)]);
      nearest.set(own, others.sort((a, b) => a[1] - b[1])[0]?.[0] ?? null);
    }
    const near = nearest.get(own);
    if (!near || set.includes(near.entry)) return [];
    return [[m.id, near.entry.id, [...set.filter((x) => x !== m), near.entry].map((x) => x.id)]];
  });
  // And every member in its nearest's place at once: two members can each stand in for another
  // mistake only together (1/r for l not normalised where no highlight shows, v reversed for no
  // specular term beside it), where neither swap alone draws the page.
  const swapped = set.map((m) => singles.find((x) => x[0] === m.id)?.[1] ?? m.id);
  const all = swapped.filter((id, i) => id !== set[i].id).length > 1 ? [swapped] : [];
  return [...singles.map(([, , ids]) => ids), ...all];
}
