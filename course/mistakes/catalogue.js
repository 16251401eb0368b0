// The catalogue of known mistakes (course/grade/README.md, "Diagnosis"): every entry a named,
// bilingual transform of a lesson's solution page. The grader renders each on every grading
// scene and names the one a failing page matches; tests/tools/mistakes.test.js shows each
// compiles and fails at least two public scenes. Never shipped (course/kit/leaks.js).
import { PHONG_MISTAKES } from './phong.js';
import { ENV_MAPPING_MISTAKES } from './env-mapping.js';
import { NORMAL_MAPPING_MISTAKES } from './normal-mapping.js';
import { applyEdits, editsCompose } from './edits.js';

/**
 * Every entry: { id, page, name: { es, en }, what: { es, en }, edits, catches, inspect? }; `inspect`:
 * the inspector's URL keys (README "Test API") that show the quantity the mistake changes, on a
 * name every kit page declares (a varying or uniform), for the links that reopen a scene.
 */
export const MISTAKES = [...PHONG_MISTAKES, ...ENV_MAPPING_MISTAKES, ...NORMAL_MAPPING_MISTAKES];

const byId = new Map(MISTAKES.map((m) => [m.id, m]));

/** The entry of `id`; throws naming the known ones. */
export function mistake(id) {
  const found = byId.get(id);
  if (!found) throw new Error(`mistakes: no mistake "${id}"; known: ${[...byId.keys()].join(', ')}`);
  return found;
}

/** The solution page `html` with the mistakes `entries` (one, or a pair) made. */
export function withMistakes(html, entries) {
  return entries.reduce((text, m) => applyEdits(text, m.edits, `${m.page}, mistake ${m.id}`), html);
}

/** Whether the mistakes `a` and `b` can be made together in one page. */
export function canPair(a, b) {
  return a !== b && a.page === b.page && editsCompose(a.edits, b.edits);
}

export { applyEdits };
