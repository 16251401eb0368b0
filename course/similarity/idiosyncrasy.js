// What marks one author's shader text rather than the lesson's answer. A short lesson has few
// correct ways to be written, so in a class most statements are common to most hand-ins and
// the class comparison sets them aside; two hand-ins that are the same text (spacing
// and comments aside) are then listed all the same, and what they share that the class does not
// (the comments they wrote, the names they chose, how they spelt numbers) is weighed: the fewer
// hand-ins hold a trait, the more it weighs, by its inverse document frequency ln(N / n), as
// in text retrieval (Spärck Jones, "A statistical interpretation of term specificity", 1972).
import { tokenize } from './glsl-tokens.js';

const KINDS = ['comment', 'name', 'number'];

/**
 * One hand-in's traits: Set of "kind\0text" for its comments, the names it chose and the
 * numbers as it spelt them, leaving out those of the kit skeleton (`kitTraits`, the same of the kit).
 */
export function traitsOf(shaders, kitTraits = new Set()) {
  const out = new Set();
  for (const s of shaders) {
    for (const t of tokenize(s.text, { comments: true })) {
      if (!KINDS.includes(t.kind)) continue;
      const key = `${t.kind}\u0000${t.text}`;
      if (!kitTraits.has(key)) out.add(key);
    }
  }
  return out;
}

/**
 * The traits two hand-ins share that at most `commonShare` of the `count` hand-ins hold (`df`:
 * Map trait -> hand-ins holding it): { rare: [{ kind, text, holders }] (rarest first, then
 * comments, names, numbers), weight: the sum of their ln(count / holders) }.
 */
export function sharedRarities(a, b, df, count, commonShare) {
  const rare = [];
  let weight = 0;
  for (const key of a) {
    if (!b.has(key)) continue;
    const holders = df.get(key);
    if (holders / count > commonShare) continue;
    const [kind, text] = key.split('\u0000');
    rare.push({ kind, text, holders });
    weight += Math.log(count / holders);
  }
  rare.sort((x, y) => x.holders - y.holders || KINDS.indexOf(x.kind) - KINDS.indexOf(y.kind) || x.text.localeCompare(y.text));
  return { rare, weight };
}
