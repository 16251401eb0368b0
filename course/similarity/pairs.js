// The pairs of hand-ins report.html's table flags as alike: the same comparison as
// similarity.html (compareHandins), reduced to ids and scores for the grader,
// which takes it as a function (grade()'s `similar`) so the grader imports nothing of this room.
import { compareHandins } from './compare.js';
import { kitSources } from './write.js';

/** [{ a, b, score }] by hand-in id, the pairs similarity.html lists; `graded` and `kit`: grade()'s. */
export function similarPairs(graded, kit) {
  const compared = graded.filter((g) => !g.rejected && g.sources).map((g) => ({ id: g.id, label: g.id, sources: g.sources }));
  return compareHandins(compared, kitSources(kit)).pairs.map((p) => ({ a: p.a.id, b: p.b.id, score: p.score }));
}
