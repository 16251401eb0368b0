// The catalogue of known mistakes (the grader's README, "Diagnosis"): every entry a named,
// bilingual transform of a lesson's solution page, most generated from the lessons' structure
// (generatedMistakes over the lessons' steps), the rest the lessons' own steps. The
// grader renders each on every grading scene and names the set a failing page's renders are
// explained by (explainPage); the catalogue's test shows each compiles and
// fails at least two public scenes, or says what it cannot be told from. Never shipped
// (the kit builder's leak check refuses it).
import { generatedMistakes } from './kinds.js';
import { LIT_MISTAKES } from './phong.js';
import { ENV_MAPPING_MISTAKES } from './env-mapping.js';
import { NORMAL_MAPPING_MISTAKES } from './normal-mapping.js';
import { applyEdits, editsCompose } from './edits.js';

// `catches`: the public scenes that must fail an entry in every engine
// (the engines' calibration test), under the limits of a renderer other than the
// references' too (the metric's limitsFor); the calibration draws the entries that have them.
const CATCHES = {
  'phong-no-inverse-square': ['default', 'side-light'],
  'phong-no-ndotl-on-specular': ['side-light', 'rough'],
  'phong-world-space': ['side-light', 'earth-above'],
  'phong-normal-object-space': ['side-light', 'earth-above'],
  'phong-texture-not-decoded': ['default', 'earth-above'],
  'phong-output-not-encoded': ['default', 'earth-above'],
  'env-normal-object-space': ['above', 'below-behind'],
  'env-normal-not-normalised': ['teapot-close'],
  'normal-texture-decoded-twice': ['default', 'bumpiness-max'],
  'normal-texture-not-decoded': ['default', 'bumpiness-max'],
  'normal-normal-object-space': ['grey-bumpy', 'fixed-lights'],
};

/**
 * The public scenes cannot tell these entries apart from another (`same`: named together, "… or
 * …"), show them at all (`unseen`: the solution's renders; never drawn), or show them beside
 * another (`hiddenBy`), with why.
 */
export const INDISTINCT = {
  'normal-bumpiness-on-z': { same: 'normal-bumpiness-ignored', why: 'normalize() undoes a scale of all three components' },
  'normal-v-reversed': { same: 'normal-no-specular', why: 'with v away from the camera, n·h is 0 wherever the light is' },
  'env-v-not-normalised': { unseen: true, why: 'reflect(k v, n) = k reflect(v, n), and a cube-map lookup ignores the length' },
  'normal-geometric-normal-not-normalised': { unseen: true, why: 'the mapped normal is normalised after the frame, which hides it' },
  'normal-tangent-not-normalised': { unseen: true, why: 'the mapped normal is normalised after the frame, which hides it' },
  // Shown alone, hidden beside another (`hiddenBy`: made with it, the page draws what it draws alone).
  'phong-ndotl-not-clamped': { hiddenBy: 'phong-no-ndotl', why: 'with n·l left out there is no n·l to clamp' },
  'normal-ndotl-not-clamped': { hiddenBy: 'normal-no-ndotl', why: 'with n·l left out there is no n·l to clamp' },
  'env-v-reversed': { hiddenBy: 'env-reflect-swapped', why: 'reflect(n, -v) = reflect(n, v): the second argument enters twice' },
};

/**
 * Sets the public scenes cannot tell apart: the entry `id` (with the entries `with`) draws what the
 * entries `set` (with the same `with`) draw, on every scene, by algebra, so the grader and the
 * self-check name either where they name one ("… or … + …"). A factor left out is two compensating
 * mistakes: l not normalised makes n·l = dot(n, toLight) = r (n·l̂), exactly (r > 0, so the clamp
 * too), and 1/r for 1/r² multiplies by r again, which is 1/r² left out; the specular sees the
 * length of l in h = normalize(l + v) unless its exponent m = roughness (≈ 0) flattens (n·h)^m,
 * so the two sets draw the same only with it (without it the highlight moves: earth-above,
 * 1.9 % of pixels off). The catalogue's test draws both sides of each, with `with` and without.
 */
export const EQUIVALENT = ['phong', 'normal'].map((p) => ({
  id: `${p}-no-inverse-square`,
  set: [`${p}-l-not-normalised`, `${p}-inverse-distance`],
  with: [`${p}-exponent-is-roughness`],
  why: 'n·l with l not normalised is r (n·l̂), and 1/r for 1/r² is r more: r² in all, which is 1/r² left out',
}));

/**
 * The sets drawing what `ids` draw by EQUIVALENT: each declared `id` of `ids`, its `with` among
 * them and no member of its `set`, replaced by its `set`, and back; [[id]], `ids` not among them.
 */
export function equivalentSets(ids) {
  const out = [];
  for (const e of EQUIVALENT) {
    if (!e.with.every((w) => ids.includes(w))) continue;
    const rest = ids.filter((id) => id !== e.id && !e.set.includes(id));
    if (ids.includes(e.id) && !e.set.some((id) => ids.includes(id))) out.push([...rest, ...e.set]);
    else if (e.set.every((id) => ids.includes(id)) && !ids.includes(e.id)) out.push([...rest, e.id]);
  }
  return out;
}

// `inspect`: the inspector's URL keys (README "Test API") that show the quantity a mistake
// changes, on a name every kit page declares (a varying or uniform), for the links that reopen a
// scene; by the kind of mistake and what it is made on.
function inspectOf(m) {
  if (/-world-space$|-v-reversed$/.test(m.id)) return { inspect: 'vPosition' };
  if (/-normal-not-normalised$/.test(m.id) && m.page !== 'normalMapping.html') return { inspect: 'vNormal', inspectAs: 'length' };
  if (/-normal-(object-space|as-point|wrong-order)$/.test(m.id)) return { inspect: 'vNormal' };
  if (/-tangent-frame-/.test(m.id)) return { inspect: 'vTangent' };
  if (/bumpiness/.test(m.id)) return { inspect: 'bumpiness' };
  return undefined;
}

/**
 * Every entry: { id, page, kind, name: { es, en }, what: { es, en }, edits, catches, inspect? }
 * (`inspect`: inspectOf).
 */
export const MISTAKES = [...generatedMistakes(), ...LIT_MISTAKES, ...ENV_MAPPING_MISTAKES, ...NORMAL_MAPPING_MISTAKES].map((m) => {
  const inspect = m.inspect ?? inspectOf(m);
  return { ...m, catches: m.catches ?? CATCHES[m.id] ?? [], ...(inspect ? { inspect } : {}) };
});

/** The entries a diagnosis draws: all but those no public scene shows. */
export const DRAWN = MISTAKES.filter((m) => !INDISTINCT[m.id]?.unseen);

const byId = new Map(MISTAKES.map((m) => [m.id, m]));

/** The entry of `id`; throws naming the known ones. */
export function mistake(id) {
  const found = byId.get(id);
  if (!found) throw new Error(`mistakes: no mistake "${id}"; known: ${[...byId.keys()].join(', ')}`);
  return found;
}

/** The solution page `html` with the mistakes `entries` (one or several) made. */
export function withMistakes(html, entries) {
  return entries.reduce((text, m) => applyEdits(text, m.edits, `${m.page}, mistake ${m.id}`), html);
}

/** Whether the mistakes `a` and `b` can be made together in one page. */
export function canPair(a, b) {
  return a !== b && a.page === b.page && editsCompose(a.edits, b.edits);
}

/** Whether every two of `entries` can be made together. */
export function canCombine(entries) {
  return entries.every((a, i) => entries.slice(i + 1).every((b) => canPair(a, b)));
}

export { applyEdits };
