// Which known mistakes a failing page looks like, from the signatures the kit carries (signature.js):
// explaining away, as the grader's search does, on the cells of the page's difference from the
// reference. Pure: the hand-in page's self-check and the grader's calibration call it.
import { MAX_OFF_SHARE, MAX_MEAN_DIFF } from './metric.js';

/**
 * Largest distance (squared difference between a page's cells and the set's, over the set's own
 * squared size) at which a page is said to have a set of mistakes: between a mistake's largest
 * distance to its own signature in another renderer (a subtle one, where the renderer's own
 * differences weigh most) and the smallest distance of a set that would be named wrong, with as
 * much to spare either way (measured on the catalogue in every calibration setup: the grader's
 * README, "The self-check names it too").
 */
export const MAX_DISTANCE = 0.8;
/** A set grows by one more mistake only when that takes what it leaves unexplained down to this share or less. */
export const IMPROVE = 0.9;
/** ...and only while what it leaves is above this share of the page's own difference (another renderer's noise is below). */
export const EXPLAINED = 0.02;
/** ...and only by one that takes the page that much closer (IMPROVE) on this many of the failing scenes it shows on, as the grader confirms a part's member. */
export const CONFIRM = 2;
/** At most this many mistakes named together, as the grader does. */
export const MAX_SET = 4;
/** Two mistakes draw the same on a page's failing scenes when their cells are this close (relative): they are named as one or the other. */
export const SAME = 0.001;

const GRADER_LIMITS = { maxOffShare: MAX_OFF_SHARE, maxMeanDiff: MAX_MEAN_DIFF };
const failsUnder = (s, limits) => s.offShare > limits.maxOffShare || s.meanDiff > limits.maxMeanDiff;

// Alpha weighs in a scene's vector as a grid of cells of that difference would.
const ALPHA_WEIGHT = 16;
// The cells of `scenes` one after the other, each scene's alpha after its cells; squared
// length; squared distance of a - b - c, over the whole and per scene (`spans`: [start, end) of each).
const joined = (sceneOf, names) => {
  const parts = names.map((n) => {
    const s = sceneOf(n);
    const out = new Float32Array(s.cells.length + 1);
    out.set(s.cells);
    out[s.cells.length] = ALPHA_WEIGHT * (s.alpha ?? 0);
    return out;
  });
  const out = new Float32Array(parts.reduce((n, p) => n + p.length, 0));
  parts.reduce((at, p) => (out.set(p, at), at + p.length), 0);
  return out;
};
const spansOf = (sceneOf, names) => {
  let at = 0;
  return names.map((n) => [at, (at += sceneOf(n).cells.length + 1)]);
};
const norm2 = (a) => a.reduce((s, v) => s + v * v, 0);
function rests2(target, predicted, add, spans) {
  return spans.map(([from, to]) => {
    let s = 0;
    for (let i = from; i < to; i++) s += (target[i] - predicted[i] - (add ? add[i] : 0)) ** 2;
    return s;
  });
}
const sum = (xs) => xs.reduce((a, b) => a + b, 0);
const rest2 = (target, predicted, add) => sum(rests2(target, predicted, add, [[0, target.length]]));

/**
 * The mistakes a failing page has, judged as the comparison that failed it judges. `entries`:
 * decodeSignatures() of the page's; `results`: the page's scenes, [{ name, pass, cells, alpha }]
 * (cellDiffs and alphaDiff of the page's render, for the failing ones); `limits` those the page's scenes were
 * judged by (limitsFor; the grader's where missing), whose figures of the signatures are read
 * (`across` ones for the comparison across renderers).
 *
 * An entry may be one of the page's mistakes when it shows (fails under the grader's limits) on a
 * scene the page fails and fails, under `limits`, no scene the page passes. The set grows as the
 * grader's does, explaining away: the entry whose cells, added to the set's, come closest to the
 * page's, while that leaves at most IMPROVE of what was left, in sum and on CONFIRM of the failing
 * scenes the entry shows on, and more than EXPLAINED of the page's difference was left, up to MAX_SET. It is named when every failing scene shows one of its
 * members, its cells lie within MAX_DISTANCE of the page's, and on every failing scene they are
 * closer to the page's than the solution's (zero) are. Returns the set's members
 * [{ ...entry, distance, alike: [entries that draw the same there], or: [[entries]: sets declared to
 * draw the same (the entry's `equivalent`)] }], [] when no set explains the
 * page, or null when the page fails nothing or a failing scene has no render.
 */
export function lookalikes({ entries, results, limits = {} }) {
  limits = { ...GRADER_LIMITS, ...limits };
  const failing = results.filter((r) => !r.pass);
  if (!failing.length || failing.some((r) => !r.cells)) return null;
  const failed = new Set(failing.map((r) => r.name));
  const names = failing.map((r) => r.name);
  const judged = (s) => (limits.across && s.across ? s.across : s);
  const shows = (e, name) => e.scenes[name] && failsUnder(e.scenes[name], GRADER_LIMITS);
  const usable = entries
    .filter((e) => names.every((n) => e.scenes[n]) && names.some((n) => shows(e, n)))
    .filter((e) => !Object.entries(e.scenes).some(([name, s]) => !failed.has(name) && failsUnder(judged(s), limits)))
    .map((e) => ({ entry: e, cells: joined((n) => e.scenes[n], names) }));
  const sceneOf = (n) => failing.find((r) => r.name === n);
  const target = joined(sceneOf, names);
  const spans = spansOf(sceneOf, names);
  const own = rests2(target, new Float32Array(target.length), null, spans);
  const whole = norm2(target);
  const set = [];
  let predicted = new Float32Array(target.length);
  let left = whole;
  let perScene = own;
  while (set.length < MAX_SET && left > EXPLAINED * whole) {
    let best = null;
    for (const u of usable) {
      if (set.includes(u)) continue;
      const per = rests2(target, predicted, u.cells, spans);
      // A mistake made shows where it is: it takes the page closer on CONFIRM of the failing
      // scenes it shows on (all, if fewer), not only in sum (where what the cells' sum cannot
      // predict of mistakes that compound, on one scene, could be chased by any entry).
      const closer = per.filter((r, i) => r <= IMPROVE * perScene[i]).length;
      if (closer < Math.min(CONFIRM, names.filter((n) => shows(u.entry, n)).length)) continue;
      const r = sum(per);
      if (!best || r < best.r) best = { u, r, per };
    }
    if (!best || best.r > IMPROVE * left) break;
    set.push(best.u);
    predicted = predicted.map((v, i) => v + best.u.cells[i]);
    left = best.r;
    perScene = best.per;
  }
  if (!set.length || !names.every((n) => set.some((u) => shows(u.entry, n)))) return [];
  const distance = left / norm2(predicted);
  // Named only when closer to the page than the solution is on every failing scene, not only in
  // sum: mistakes that compound (a factor beside another) add up badly, and a set that explains
  // the larger scenes can leave a smaller one further off than the solution does.
  if (distance > MAX_DISTANCE || perScene.some((r, i) => r >= own[i])) return [];
  const ids = set.map((u) => u.entry.id);
  const byId = new Map(entries.map((e) => [e.id, e]));
  return set.map((u) => ({
    ...u.entry,
    distance,
    alike: usable.filter((o) => o !== u && !set.includes(o) && rest2(u.cells, o.cells) <= SAME * norm2(u.cells)).map((o) => o.entry),
    // The sets the catalogue declares draw what this member does beside the set's others (the
    // kit's `equivalent`: its `with` named too, none of its `set`).
    or: (u.entry.equivalent ?? [])
      .filter((q) => q.with.every((w) => ids.includes(w)) && !q.set.some((id) => ids.includes(id)) && q.set.every((id) => byId.has(id)))
      .map((q) => q.set.map((id) => byId.get(id))),
  }));
}

/** The ids lookalikes() named, each with its look-alikes and its equivalent sets ("a+b"): [[id, ...alike ids, ...sets]]. */
export function namedIds(found) {
  return (found ?? []).map((m) => [m.id, ...m.alike.map((a) => a.id), ...(m.or ?? []).map((set) => set.map((a) => a.id).join('+'))]);
}

/** A named member as text: it, its look-alikes and its equivalent sets, each `quote`d, joined by `or` (sets' members by " + "). */
export function memberText(m, quote, or) {
  return [[m, ...m.alike].map((a) => quote(a.name)).join(or), ...(m.or ?? []).map((set) => set.map((a) => quote(a.name)).join(' + '))].join(
    or,
  );
}

/** What the hand-in page says of lookalikes(): [{ es, en }] lines, or [] when it says nothing. */
export function lookalikeLines(found) {
  if (!found) return [];
  if (!found.length)
    return [{ es: 'No se parece a ningún error conocido del catálogo.', en: 'It looks like no known mistake of the catalogue.' }];
  const names = (quote, or, and) => found.map((m) => memberText(m, quote, or)).join(and);
  const many = found.length > 1;
  return [
    {
      es: `${many ? 'Parecen errores conocidos' : 'Parece un error conocido'}: ${names((n) => `«${n.es}»`, ' o ', ' y ')}.`,
      en: `Looks like ${many ? 'known mistakes' : 'a known mistake'}: ${names((n) => `“${n.en}”`, ' or ', ' and ')}.`,
    },
    ...[...new Map(found.flatMap((m) => [m, ...m.alike, ...(m.or ?? []).flat()]).map((m) => [m.id, m])).values()].map((m) => ({
      es: m.what.es,
      en: m.what.en,
    })),
  ];
}
