// How well the diagnosis (explainPage) names what it is shown: every catalogue entry
// alone and sampled combinations of two to four, each drawn as a student's page would be and
// explained against the catalogue; per case the set named, whether it is right (the set made, up
// to look-alikes), partly right (a part of it, "something else" said) or wrong (an entry not
// made), and the residuals, from which the precision/recall table over the thresholds is made.
// npm run bench:diagnosis; the figures go in the grader's README.
import { startLab } from '../../infra/browser.js';
import { LESSONS } from '../../lesson/pages.js';
import { loadScenes, DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { DRAWN, INDISTINCT, canCombine } from '../../course/mistakes/catalogue.js';
import { compareImages } from '../../lesson/metric.js';
import { explainPage } from '../../course/grade/explain.js';
import { drawer } from './draw-catalogue.js';

// A small seeded generator (mulberry32), so a sample is the same on every run.
function random(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `count` combinations of 2-4 entries of `entries` that can be made together, seeded. */
export function sampleCombinations(entries, count, seed = 1) {
  const next = random(seed);
  const out = [];
  const seen = new Set();
  for (let tries = 0; out.length < count && tries < count * 50; tries++) {
    const size = 2 + Math.floor(next() * 3);
    const set = [];
    while (set.length < size) {
      const e = entries[Math.floor(next() * entries.length)];
      if (!set.includes(e)) set.push(e);
    }
    const key = set
      .map((m) => m.id)
      .sort()
      .join('+');
    if (seen.has(key) || !canCombine(set)) continue;
    seen.add(key);
    out.push(set);
  }
  return out;
}

const canonical = (id) => INDISTINCT[id]?.same ?? id;

const RANK = ['right', 'same render', 'part', 'wrong'];

/**
 * 'right' | 'same render' | 'part' | 'wrong' | 'none': what a diagnosis named against the set
 * `truth` made; of the sets it named as alternatives ("… or …"), the one the set made is.
 */
export function judge(found, truth) {
  if (found.verdict === 'none') return 'none';
  const sets = found.alternatives?.length ? found.alternatives : [found.set];
  return sets.map((set) => judgeSet(found, set, truth)).sort((a, b) => RANK.indexOf(a) - RANK.indexOf(b))[0];
}

function judgeSet(found, set, truth) {
  // A mistake the catalogue says another made with it hides is not for a render to tell.
  const ids = truth.map((m) => m.id);
  const made = new Set(ids.filter((id) => !ids.includes(INDISTINCT[id]?.hiddenBy)).map(canonical));
  const named = set.map((m) => canonical(m.id));
  if (named.some((id) => !made.has(id))) return 'wrong';
  if (found.verdict === 'explained' && named.length === made.size) return 'right';
  // Fewer entries drawing the very images of the set made, which the catalogue does not say:
  // counted apart, not as right.
  const same = found.verdict === 'explained' && found.residual && Object.values(found.residual).every((r) => r.pass);
  return same ? 'same render' : 'part';
}

/**
 * benchDiagnosis({ combos per page, seed, engine ('chromium' | 'firefox'), onCase }) -> { cases: [{ page, truth, named, verdict,
 * judged, visible, residual, difference }] }: each entry alone, then the sampled combinations.
 * `visible`: the truth fails a public scene (else nothing can be named).
 */
export async function benchDiagnosis({ combos = 8, seed = 1, engine = 'chromium', onCase = () => {} } = {}) {
  const scenes = loadScenes([DEFAULT_SCENES]);
  const lab = await startLab({ engine });
  const cases = [];
  try {
    for (const page of LESSONS.filter((p) => DRAWN.some((m) => m.page === p))) {
      const d = await drawer(lab, page, scenes);
      const cache = new Map();
      const draw = async (set) => {
        const key = set
          .map((m) => m.id)
          .sort()
          .join('+');
        if (!cache.has(key)) cache.set(key, (await d.draw(set)).images);
        return cache.get(key);
      };
      const fails = (images) => new Set(Object.keys(images).filter((n) => !compareImages(d.references[n], images[n]).pass));
      const singles = [];
      for (const entry of DRAWN.filter((m) => m.page === page)) {
        const images = await draw([entry]);
        singles.push({ entry, images, fails: images && fails(images) });
      }
      const truths = [
        ...singles.map((s) => [s.entry]),
        ...sampleCombinations(
          singles.filter((s) => s.fails?.size).map((s) => s.entry),
          combos,
          seed,
        ),
      ];
      for (const truth of truths) {
        const student = await draw(truth);
        if (!student) continue;
        const failing = fails(student);
        const found = failing.size
          ? await explainPage({
              reference: d.references,
              student,
              failing,
              singles,
              drawSet: draw,
              opaque: async () => (await d.draw(truth, { opaque: true })).images,
            })
          : { verdict: 'none', set: [] };
        const c = {
          page,
          truth: truth.map((m) => m.id),
          named: found.set.map((m) => m.id),
          alternatives: (found.alternatives ?? []).map((set) => set.map((m) => m.id)),
          verdict: found.verdict,
          judged: failing.size ? judge(found, truth) : 'passes',
          residual: found.residual,
          difference: found.difference,
          failing: [...failing],
          drawn: found.drawn ?? 0,
        };
        cases.push(c);
        onCase(c);
      }
      await d.close();
    }
  } finally {
    await lab.close();
  }
  return { cases };
}

/** The confusion summary: per kind of case (one entry, combinations of n), right / part / wrong / none. */
export function confusion(cases) {
  const rows = new Map();
  for (const c of cases) {
    if (c.judged === 'passes') continue;
    const kind = c.truth.length === 1 ? 'single' : `${c.truth.length} together`;
    const row = rows.get(kind) ?? { kind, cases: 0, right: 0, same: 0, part: 0, wrong: 0, none: 0 };
    row.cases++;
    row[c.judged === 'same render' ? 'same' : c.judged]++;
    rows.set(kind, row);
  }
  return [...rows.values()];
}
