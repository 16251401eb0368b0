// What the calibration draws of a lesson page: the solution, its correct rewrites and the known
// mistakes of the catalogue made in it, alone and (to ask the naming) in sets, each with its HTML
// and what it must do (pass every scene, or fail the scenes meant to catch it). The drawing run
// and its replay from a run's renders build the same list, so a replay finds each render by name.
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { CORRECT_REWRITES } from '../mistakes/rewrites.js';
import { applyEdits } from '../mistakes/edits.js';
import { DRAWN, MISTAKES, withMistakes } from '../mistakes/catalogue.js';

/**
 * The candidates of one lesson page: the solution, then its variants, each with its HTML. With
 * `naming` 'all', every entry a diagnosis draws (not only those with scenes meant to catch them) and the
 * sets of entries `combos` ([[entry, ...]]) made together, each with its `truth` (the entries made).
 */
export function candidates(page, root = REPO_ROOT, { naming = false, combos = [] } = {}) {
  const solution = fs.readFileSync(path.join(root, page), 'utf8');
  return [
    { name: 'solution', correct: true, fails: [], html: solution },
    ...CORRECT_REWRITES.filter((v) => v.page === page).map((v) => ({
      name: v.name,
      correct: true,
      fails: [],
      html: applyEdits(solution, v.edits, `${page}, ${v.name}`),
    })),
    // A mistake's `catches` are the scenes meant to catch it in every engine; those with none are
    // subtle ones only the grader's own renderer is asked to show (the catalogue's tests).
    ...(naming === 'all' ? DRAWN : MISTAKES.filter((m) => m.catches.length))
      .filter((m) => m.page === page)
      .map((m) => ({ name: m.id, correct: false, fails: m.catches, truth: [m], html: withMistakes(solution, [m]) })),
    ...combos
      .filter((set) => set[0].page === page)
      .map((set) => ({
        name: set.map((m) => m.id).join('+'),
        correct: false,
        fails: [],
        truth: set,
        html: withMistakes(solution, set),
      })),
  ];
}
