// Hand-ins whose shader code is nearly the same, for a human to look at; it never changes a
// grade. Each shader is cut into statements (course/similarity/glsl-tokens.js: comments, spacing,
// names and number spelling normalised away). Left out of the comparison: the kit skeleton's
// own statements (course/kit/pages.js readKitPages(): the solution page with its solution blocks
// stripped, which every hand-in starts from) and statements more than `commonShare` of the
// hand-ins contain (the unavoidable lines of a correct answer, such as vNormal = normalMatrix
// * normal). A pair's score is the weighted Jaccard index of what is left: statements and
// pairs of consecutive statements (so the same order counts), each weighed by its token count.
// Two hand-ins whose shaders are the same text (spacing and comments aside) are always listed,
// first, whatever the class shares: the common rule would otherwise set aside all they share
// when everyone's answer is alike. Every listed pair carries what it shares that the class does
// not (course/similarity/idiosyncrasy.js), rarest first, which orders the identical ones.
import { statements } from './glsl-tokens.js';
import { writtenText, traitsOf, sharedRarities } from './idiosyncrasy.js';

export const DEFAULTS = { commonShare: 0.5, minScore: 0.5, maxPairs: 30, minHandinsForCommon: 4 };

/**
 * One hand-in's statements per shader: { key ('phong.html vertexShader'), units: [{ norm,
 * first, last, start, end, weight }] } with lines in the student's file (the shader's firstLine
 * added) and start/end offsets in the shader's text.
 */
function shaderUnits(sources) {
  const shaders = [];
  for (const [page, byId] of Object.entries(sources)) {
    for (const [id, shader] of Object.entries(byId)) {
      const text = typeof shader === 'string' ? shader : shader.text;
      const offset = typeof shader === 'string' ? 0 : (shader.firstLine ?? 1) - 1;
      const units = statements(text).map((s) => ({
        norm: s.norm,
        first: s.first + offset,
        last: s.last + offset,
        start: s.start,
        end: s.end,
        weight: s.tokens.length,
      }));
      shaders.push({ key: `${page} ${id}`, page, id, text, offset, units });
    }
  }
  return shaders;
}

// The compared features of one shader: its statements and its pairs of consecutive statements.
function features(units) {
  const out = units.map((u) => ({ key: u.norm, weight: u.weight, unit: u }));
  for (let i = 1; i < units.length; i++) {
    out.push({ key: `${units[i - 1].norm} ⏎ ${units[i].norm}`, weight: units[i - 1].weight + units[i].weight, pair: true });
  }
  return out;
}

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
  const kit = new Set(kitShaders.flatMap((s) => s.units.map((u) => `${s.key}\u0000${u.norm}`)));
  const kitTraits = traitsOf(kitShaders);
  const prepared = handins.map((h) => ({ handin: h, shaders: shaderUnits(h.sources) }));
  const df = new Map(); // trait -> hand-ins holding it
  for (const p of prepared) {
    for (const s of p.shaders) s.units = s.units.filter((u) => !kit.has(`${s.key}\u0000${u.norm}`));
    // Only a hand-in that wrote something of its own can be identical to another.
    p.written = p.shaders.some((s) => s.units.length)
      ? p.shaders
          .map((s) => `${s.key}\u0000${writtenText(s.text)}`)
          .sort()
          .join('\u0001')
      : null;
    p.traits = traitsOf(p.shaders, kitTraits);
    for (const t of p.traits) df.set(t, (df.get(t) ?? 0) + 1);
  }
  // In how many hand-ins each statement occurs (per shader).
  const seen = new Map();
  for (const p of prepared) {
    const mine = new Set(p.shaders.flatMap((s) => s.units.map((u) => `${s.key}\u0000${u.norm}`)));
    for (const key of mine) seen.set(key, (seen.get(key) ?? 0) + 1);
  }
  const common = new Set();
  if (prepared.length >= minHandinsForCommon) {
    for (const [key, count] of seen) if (count / prepared.length > commonShare) common.add(key);
  }
  for (const p of prepared) {
    p.bags = new Map();
    for (const s of p.shaders) {
      const units = s.units.filter((u) => !common.has(`${s.key}\u0000${u.norm}`));
      const bag = new Map();
      for (const f of features(units)) {
        const entry = bag.get(f.key) ?? { weight: f.weight, units: [] };
        if (f.unit) entry.units.push(f.unit);
        entry.count = (entry.count ?? 0) + 1;
        bag.set(f.key, entry);
      }
      p.bags.set(s.key, { shader: s, bag });
    }
  }
  const ranking = [];
  const pairs = [];
  for (let i = 0; i < prepared.length; i++) {
    for (let j = i + 1; j < prepared.length; j++) {
      const [A, B] = [prepared[i], prepared[j]];
      let inter = 0;
      let union = 0;
      const shared = [];
      for (const key of new Set([...A.bags.keys(), ...B.bags.keys()])) {
        const a = A.bags.get(key)?.bag ?? new Map();
        const b = B.bags.get(key)?.bag ?? new Map();
        for (const f of new Set([...a.keys(), ...b.keys()])) {
          const fa = a.get(f);
          const fb = b.get(f);
          const w = (fa ?? fb).weight;
          const ca = fa?.count ?? 0;
          const cb = fb?.count ?? 0;
          inter += w * Math.min(ca, cb);
          union += w * Math.max(ca, cb);
          if (fa && fb) {
            const { page, id } = A.bags.get(key).shader;
            for (let k = 0; k < Math.min(fa.units.length, fb.units.length); k++)
              shared.push({ page, id, left: fa.units[k], right: fb.units[k] });
          }
        }
      }
      const identical = A.written !== null && A.written === B.written;
      const score = identical ? 1 : union > 0 ? inter / union : 0;
      ranking.push({ a: A.handin, b: B.handin, score, identical });
      if (identical || (score >= minScore && score > 0)) {
        // The same text has the same statements in the same order: all of them are shown.
        if (identical) {
          const other = new Map(B.shaders.map((s) => [s.key, s]));
          shared.splice(
            0,
            shared.length,
            ...A.shaders.flatMap((s) => s.units.map((u, n) => ({ page: s.page, id: s.id, left: u, right: other.get(s.key).units[n] }))),
          );
        }
        shared.sort((x, y) => x.page.localeCompare(y.page) || x.id.localeCompare(y.id) || x.left.first - y.left.first);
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
