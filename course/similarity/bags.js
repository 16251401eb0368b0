// What the similarity comparison takes of a shader, for a class (compareHandins) and against pages from
// elsewhere (matchOutside) alike: its statements with their lines in the file they
// came from, and the bag of features left once the kit skeleton's and the common statements are
// set aside: each statement and, unless `order` is off, each pair of consecutive statements (so
// the same order counts), weighed by its token count. Two bags score their weighted Jaccard index.
import { statements } from './glsl-tokens.js';

/**
 * One document's statements per shader: [{ key ('phong.html vertexShader'), page, id, text,
 * offset, written, units: [{ key (unitKey's), norm, tokens (compared forms), first, last, start,
 * end, weight }] }] with
 * lines in the document's file (the shader's firstLine added) and start/end offsets in its text.
 * `sources`: { page: { shaderId: text | { text, firstLine } } }.
 */
export function shaderUnits(sources) {
  const shaders = [];
  for (const [page, byId] of Object.entries(sources)) {
    for (const [id, shader] of Object.entries(byId)) {
      const text = typeof shader === 'string' ? shader : shader.text;
      const offset = typeof shader === 'string' ? 0 : (shader.firstLine ?? 1) - 1;
      const key = `${page} ${id}`;
      const cut = statements(text);
      const units = cut.map((s) => ({
        key: `${key}\u0000${s.norm}`,
        norm: s.norm,
        tokens: s.tokens.map((t) => t.norm),
        first: s.first + offset,
        last: s.last + offset,
        start: s.start,
        end: s.end,
        weight: s.tokens.length,
      }));
      // Its tokens as written, spacing and comments dropped: what two copies of one text share.
      const written = cut.map((s) => s.tokens.map((t) => t.text).join(' ')).join(' ');
      shaders.push({ key, page, id, text, offset, units, written });
    }
  }
  return shaders;
}

/** The key a statement is counted under: its shader (page and id) and its compared form. */
export const unitKey = (shader, unit) => unit.key;

// The compared features of one shader: its statements and its pairs of consecutive statements.
function features(units, order = true) {
  const out = units.map((u) => ({ key: u.norm, weight: u.weight, unit: u }));
  for (let i = 1; order && i < units.length; i++) {
    out.push({ key: `${units[i - 1].norm} ⏎ ${units[i].norm}`, weight: units[i - 1].weight + units[i].weight, pair: true });
  }
  return out;
}

/**
 * Map shader key -> { shader, bag: Map feature -> { weight, units, count }, total (the bag's
 * weight, each feature's weight times its count) } of the given units.
 */
export function bagsOf(shaders, unitsOf = (s) => s.units, order = true) {
  const bags = new Map();
  for (const s of shaders) {
    const bag = new Map();
    let total = 0;
    for (const f of features(unitsOf(s), order)) {
      const entry = bag.get(f.key) ?? { weight: f.weight, units: [], count: 0 };
      if (f.unit) entry.units.push(f.unit);
      entry.count++;
      total += f.weight;
      bag.set(f.key, entry);
    }
    bags.set(s.key, { shader: s, bag, total });
  }
  return bags;
}

/**
 * Two documents' bags compared: { score (weighted Jaccard: the sum over features of the smaller
 * weight over the sum of the larger, 0 when both are empty), shared: [{ page, id, left: unit,
 * right: unit }] (the statements both hold, A's page and id) }. The sum of the larger is the two
 * bags' totals less the sum of the smaller, so only the features A holds are visited.
 */
export function scoreBags(A, B) {
  let inter = 0;
  let totals = 0;
  const shared = [];
  for (const b of B.values()) totals += b.total;
  for (const [key, a] of A) {
    totals += a.total;
    const b = B.get(key)?.bag;
    if (!b) continue;
    for (const [f, fa] of a.bag) {
      const fb = b.get(f);
      if (!fb) continue;
      inter += fa.weight * Math.min(fa.count, fb.count);
      const { page, id } = a.shader;
      for (let k = 0; k < Math.min(fa.units.length, fb.units.length); k++) shared.push({ page, id, left: fa.units[k], right: fb.units[k] });
    }
  }
  const union = totals - inter;
  return { score: union > 0 ? inter / union : 0, shared };
}

/** Shared statements in reading order: page, shader, then the left document's line. */
export const byPlace = (x, y) => x.page.localeCompare(y.page) || x.id.localeCompare(y.id) || x.left.first - y.left.first;

/** Every statement of two documents of the same text (spacing and comments aside), side by side. */
export function allShared(left, right) {
  const other = new Map(right.map((s) => [s.key, s]));
  return left.flatMap((s) => s.units.map((u, n) => ({ page: s.page, id: s.id, left: u, right: other.get(s.key).units[n] })));
}
