// Hand-ins whose shader code is nearly the same, for a human to look at; it never changes a
// grade. Each shader is cut into statements (the GLSL tokenizer: comments, spacing,
// names and number spelling normalised away). Left out of the comparison: the kit skeleton's
// own statements (the kit's readKitPages(): the solution page with its solution blocks
// stripped, which every hand-in starts from) and statements more than `commonShare` of the
// hand-ins contain (the unavoidable lines of a correct answer, such as vNormal = normalMatrix
// * normal). A pair's score is the weighted Jaccard index of what is left: statements and
// pairs of consecutive statements (so the same order counts), each weighed by its token count.
// Two hand-ins whose shaders are the same text (spacing and comments aside) are always listed,
// first, whatever the class shares: the common rule would otherwise set aside all they share
// when everyone's answer is alike. Every listed pair carries what it shares that the class does
// not (traitsOf, sharedRarities), rarest first, which orders the identical ones.
import { shaderUnits, unitKey, bagsOf, scoreBags, byPlace, allShared } from './bags.js';
import { traitsOf, sharedRarities } from './idiosyncrasy.js';

export const DEFAULTS = { commonShare: 0.5, minScore: 0.5, maxPairs: 30, minHandinsForCommon: 4 };

/**
 * Compares every pair. `handins`: [{ id, label, sources: { page: { shaderId: text | { text,
 * firstLine } } } }]; `kitSources`: the kit skeleton's shaders in the same shape. Returns
 * { pairs: [{ a, b, score, identical, shared: [{ page, id, left: unit, right: unit }], rare:
 * [{ kind, text, holders }], weight }] (the identical ones first, by weight; then the others at
 * minScore or above, best first, at most maxPairs), ranking: every pair's { a, b, score,
 * identical } best first, excluded: { kit, common }: how many distinct statements were left
 * out, identical: how many pairs are the same text }.
 */
export function compareHandins(handins, kitSources, options = {}) {
  const { commonShare, minScore, maxPairs, minHandinsForCommon } = { ...DEFAULTS, ...options };
  const kitShaders = shaderUnits(kitSources);
  const kit = new Set(kitShaders.flatMap((s) => s.units.map((u) => unitKey(s, u))));
  const kitTraits = traitsOf(kitShaders);
  const prepared = handins.map((h) => ({ handin: h, shaders: shaderUnits(h.sources) }));
  const df = new Map(); // trait -> hand-ins holding it
  for (const p of prepared) {
    for (const s of p.shaders) s.units = s.units.filter((u) => !kit.has(unitKey(s, u)));
    // Only a hand-in that wrote something of its own can be identical to another.
    p.written = p.shaders.some((s) => s.units.length)
      ? p.shaders
          .map((s) => `${s.key}\u0000${s.written}`)
          .sort()
          .join('\u0001')
      : null;
    p.traits = traitsOf(p.shaders, kitTraits);
    for (const t of p.traits) df.set(t, (df.get(t) ?? 0) + 1);
  }
  // In how many hand-ins each statement occurs (per shader).
  const seen = new Map();
  for (const p of prepared) {
    const mine = new Set(p.shaders.flatMap((s) => s.units.map((u) => unitKey(s, u))));
    for (const key of mine) seen.set(key, (seen.get(key) ?? 0) + 1);
  }
  const common = new Set();
  if (prepared.length >= minHandinsForCommon) {
    for (const [key, count] of seen) if (count / prepared.length > commonShare) common.add(key);
  }
  for (const p of prepared) p.bags = bagsOf(p.shaders, (s) => s.units.filter((u) => !common.has(unitKey(s, u))));
  const ranking = [];
  const pairs = [];
  for (let i = 0; i < prepared.length; i++) {
    for (let j = i + 1; j < prepared.length; j++) {
      const [A, B] = [prepared[i], prepared[j]];
      const { score: jaccard, shared } = scoreBags(A.bags, B.bags);
      const identical = A.written !== null && A.written === B.written;
      const score = identical ? 1 : jaccard;
      ranking.push({ a: A.handin, b: B.handin, score, identical });
      if (identical || (score >= minScore && score > 0)) {
        // The same text has the same statements in the same order: all of them are shown.
        if (identical) shared.splice(0, shared.length, ...allShared(A.shaders, B.shaders));
        shared.sort(byPlace);
        pairs.push({
          a: A.handin,
          b: B.handin,
          score,
          identical,
          shared,
          ...sharedRarities(A.traits, B.traits, df, prepared.length, commonShare),
        });
      }
    }
  }
  ranking.sort((x, y) => y.score - x.score);
  const same = pairs.filter((p) => p.identical).sort((x, y) => y.weight - x.weight);
  const alike = pairs.filter((p) => !p.identical).sort((x, y) => y.score - x.score);
  return {
    pairs: [...same, ...alike.slice(0, maxPairs)],
    ranking,
    excluded: { kit: kit.size, common: common.size },
    identical: same.length,
    options: { commonShare, minScore },
  };
}
