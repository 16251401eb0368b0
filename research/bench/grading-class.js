// The class the grading benchmarks grade: the solution, each known mistake alone (the
// catalogue) and each correct rewrite (CORRECT_REWRITES), as zipped hand-ins with a readme, in
// turn. A class where every kind is known lets a benchmark say what each hand-in should score
// and be named as; the grading, cut and report benchmarks grade the same one.
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../course/grade/grade.js';
import { readKitPages } from '../../course/kit/pages.js';
import { LESSONS } from '../../lesson/pages.js';
import { readmeFor, zipFiles } from './handin-zips.js';
import { CORRECT_REWRITES } from '../../course/mistakes/rewrites.js';
import { applyEdits } from '../../course/mistakes/edits.js';
import { MISTAKES, withMistakes } from '../../course/mistakes/catalogue.js';

/**
 * The kinds of hand-in a class is made of: { name, page (the one it changes, or null), mistake
 * (its catalogue id, or null), html(solution page) }: the solution, each mistake, each correct rewrite.
 */
export const CLASS_KINDS = [
  { name: 'solution', page: null, mistake: null, html: (text) => text },
  ...MISTAKES.map((m) => ({ name: m.id, page: m.page, mistake: m.id, html: (text) => withMistakes(text, [m]) })),
  ...CORRECT_REWRITES.map((c) => ({
    name: c.name,
    page: c.page,
    mistake: null,
    html: (text) => applyEdits(text, c.edits, `${c.page}, ${c.name}`),
  })),
];

/** Writes `count` hand-ins into `dir`: each of CLASS_KINDS in turn, over and over. */
export function buildClass(dir, count, root = REPO_ROOT) {
  const { solution } = readKitPages(root);
  fs.mkdirSync(dir, { recursive: true });
  const made = [];
  for (let i = 0; i < count; i++) {
    const kind = CLASS_KINDS[i % CLASS_KINDS.length];
    const group = 100 + i;
    const pages = Object.fromEntries(LESSONS.map((p) => [p, p === kind.page ? kind.html(solution[p]) : solution[p]]));
    const file = path.join(dir, `VID_practica03_Grupo${group}.zip`);
    fs.writeFileSync(file, zipFiles({ ...pages, 'README.md': readmeFor(group) }));
    made.push({ file, kind });
  }
  return made;
}
