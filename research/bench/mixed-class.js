// A class as a real one is: every page with zero to four known mistakes made together (seeded),
// for the grading benchmark's time with the diagnosis (npm run bench:grading -- --class mixed),
// and what the diagnosis named on each failing page against what was made.
import fs from 'node:fs';
import path from 'node:path';
import { readKitPages } from '../../course/kit/pages.js';
import { LESSONS } from '../../lesson/pages.js';
import { DRAWN, INDISTINCT, canCombine, withMistakes } from '../../course/mistakes/catalogue.js';
import { readmeFor, zipFiles } from './handin-zips.js';
import { random } from './random.js';

// The entries a page can be given: drawn, and not drawing what another draws.
const MADE = DRAWN.filter((m) => !INDISTINCT[m.id]?.same);

/** Up to `size` entries of `page` that can be made together, drawn by `next`. */
function mistakesFor(page, size, next) {
  const pool = MADE.filter((m) => m.page === page);
  const set = [];
  for (let tries = 0; set.length < size && tries < 50; tries++) {
    const m = pool[Math.floor(next() * pool.length)];
    if (!set.includes(m) && canCombine([...set, m])) set.push(m);
  }
  return set;
}

/**
 * Writes `count` hand-ins into `dir`, each page with 0 to 4 mistakes (each count as likely),
 * seeded; returns [{ file, handin (its number in the class, from 0), made: { page: [entry] } }].
 * `only` (a Set of numbers): just those hand-ins of the same class are written (to grade the
 * pages a run named wrong again, alone).
 */
export function buildMixedClass(dir, count, root, seed = 25, only = null) {
  const { solution } = readKitPages(root);
  const next = random(seed);
  fs.mkdirSync(dir, { recursive: true });
  const out = [];
  for (let i = 0; i < count; i++) {
    const group = 100 + i;
    const made = Object.fromEntries(LESSONS.map((p) => [p, mistakesFor(p, Math.floor(next() * 5), next)]));
    const pages = Object.fromEntries(LESSONS.map((p) => [p, withMistakes(solution[p], made[p])]));
    if (only && !only.has(i)) continue;
    const file = path.join(dir, `VID_practica03_Grupo${group}.zip`);
    fs.writeFileSync(file, zipFiles({ ...pages, 'README.md': readmeFor(group) }));
    out.push({ file, handin: i, made });
  }
  return out;
}

const canonical = (id) => INDISTINCT[id]?.same ?? id;

/**
 * Over the class's failing pages, what the diagnosis named: { failing, right (every mistake made,
 * nothing else), part (some of them, "something else" said), wrong (a mistake not made), none,
 * wrongCases: [{ handin, page, made, named }] }.
 */
export function mixedConfusion(made, graded) {
  const counts = { failing: 0, right: 0, part: 0, wrong: 0, none: 0, wrongCases: [] };
  made.forEach(({ made: pages, handin }, i) => {
    for (const page of LESSONS) {
      const r = graded[i].pages[page];
      if (!r || r.scenes.every((s) => s.pass)) continue;
      counts.failing++;
      const ids = pages[page].map((m) => m.id);
      const truth = new Set(ids.filter((id) => !ids.includes(INDISTINCT[id]?.hiddenBy)).map(canonical));
      // The set found comes first; the others put a member's look-alikes in its place, or a set
      // the catalogue declares draws the same (EQUIVALENT): the one of only mistakes made counts.
      const options = (r.diagnosis?.matches ?? []).map((set) => set.map((m) => canonical(m.id)));
      const named = options.find((set) => set.every((id) => truth.has(id))) ?? options[0];
      if (!named) counts.none++;
      else if (named.some((id) => !truth.has(id))) {
        counts.wrong++;
        counts.wrongCases.push({ handin, page, made: [...truth], named });
      } else if (!r.diagnosis.partial && named.length === truth.size) counts.right++;
      else counts.part++;
    }
  });
  return counts;
}
