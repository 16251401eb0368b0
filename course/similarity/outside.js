// A class against pages from elsewhere (earlier years' hand-ins, public repositories, pages the
// instructor collected: readOutside reads them), as JPlag and MOSS
// compare a class with earlier submissions and a base of known code. Each hand-in's lesson page
// is compared with the outside pages of the same lesson as with a classmate's
// (the same statements, the kit skeleton's and the common ones set
// aside, the weighted Jaccard index; a page of the same text is always listed) but on the
// statements alone, without the pairs of consecutive ones: a page taken from elsewhere is
// often disguised by reordering its independent statements, which breaks those pairs and
// leaves every statement (`order: true` counts them as the class comparison does). Nor is it
// compared with all of them: the pages are indexed by their winnowed k-gram fingerprints
// (MOSS's scheme), and a hand-in is scored only against the few pages that share the most
// fingerprints with it (what that saves: bench RESULTS, "Similarity against pages
// from elsewhere"). Common here is what more than `commonShare`
// of the class, or of the outside pages of that lesson, contain: thousands of solutions of the
// same lesson share its unavoidable lines as a class does. A match is ordered by what the
// readme says of it (citationOf), then by score. It is for a human to judge:
// nothing here reaches a grade, a reason or a student's feedback.
import { LESSONS } from '../../lesson/pages.js';
import { shaderUnits, unitKey, bagsOf, scoreBags, byPlace, allShared } from './bags.js';
import { fingerprints, saltOf } from './winnow.js';
import { citationOf, CITATION_ORDER } from './citation.js';
import { DEFAULTS } from './compare.js';

export const OUTSIDE_DEFAULTS = { ...DEFAULTS, candidates: 20, perPage: 3, minShared: 2, order: false };

// A page's text as compared for identity (null when nothing of its own is left: two untouched
// kits are not a match).
const writtenOf = (shaders) =>
  shaders.some((s) => s.units.length)
    ? shaders
        .map((s) => `${s.id}\u0000${s.written}`)
        .sort()
        .join('\u0001')
    : null;

// A document's shaders with the kit skeleton's statements taken out, and its text as compared.
function prepare(sources, kit) {
  const shaders = shaderUnits(sources);
  for (const s of shaders) s.units = s.units.filter((u) => !kit.has(unitKey(s, u)));
  return { shaders, written: writtenOf(shaders) };
}

// How many documents hold each statement, and which of them more than `share` of them hold.
function commonOf(docs, share, minimum) {
  if (docs.length < minimum) return [];
  const seen = new Map();
  for (const d of docs)
    for (const key of new Set(d.shaders.flatMap((s) => s.units.map((u) => unitKey(s, u))))) seen.set(key, (seen.get(key) ?? 0) + 1);
  return [...seen].filter(([, n]) => n / docs.length > share).map(([key]) => key);
}

// The lessons an outside page is compared as: the one its file is named after; else the one
// whose kit skeleton it shares most statements with (a renamed copy of the lesson); else all.
function lessonsOf(page, kitShaders) {
  if (page.lesson) return [page.lesson];
  let best = [];
  let most = 0;
  for (const lesson of LESSONS) {
    const mine = shaderUnits({ [lesson]: page.shaders });
    const kit = new Set(kitShaders.filter((s) => s.page === lesson).flatMap((s) => s.units.map((u) => u.norm)));
    const n = mine.reduce((sum, s) => sum + s.units.filter((u) => kit.has(u.norm)).length, 0);
    if (n > most) [best, most] = [[lesson], n];
  }
  return best.length ? best : LESSONS;
}

/**
 * Compares a class with pages from elsewhere. `handins`: [{ id, label, sources (as compareHandins
 * takes them), readmeSources (the readme's "Fuentes consultadas" text, or null) }]; `outside`:
 * readOutside()'s { pages, skipped }; `kitSources`: the kit skeleton's shaders. Returns { matches:
 * [{ handin, page (the lesson), outside: { file, label, source }, score, identical, shared,
 * citation ('none' | 'other' | 'cited'), citedAs }] (no source named first, cited last, then
 * best first; at most perPage per hand-in page), compared: { handins, pages, skipped },
 * excluded: { kit, common }, options, seconds }.
 */
export function matchOutside(handins, outside, kitSources, options = {}) {
  const started = performance.now();
  const opts = { ...OUTSIDE_DEFAULTS, ...options };
  const kitShaders = shaderUnits(kitSources);
  const kit = new Set(kitShaders.flatMap((s) => s.units.map((u) => unitKey(s, u))));
  const docs = outside.pages.flatMap((page) =>
    lessonsOf(page, kitShaders).map((lesson) => ({ page, lesson, ...prepare({ [lesson]: page.shaders }, kit) })),
  );
  const own = handins.map((handin) => ({ handin, ...prepare(handin.sources, kit) }));
  const common = new Set(commonOf(own, opts.commonShare, opts.minHandinsForCommon));
  for (const lesson of LESSONS) {
    const ofLesson = docs.filter((d) => d.lesson === lesson);
    for (const key of commonOf(ofLesson, opts.commonShare, opts.minHandinsForCommon)) common.add(key);
  }
  const kept = (s) => s.units.filter((u) => !common.has(unitKey(s, u)));
  const printsOf = (shaders) => {
    const prints = new Set();
    for (const s of shaders) {
      const tokens = [];
      for (const u of kept(s)) for (const t of u.tokens) tokens.push(t);
      for (const print of fingerprints(tokens, saltOf(s.id))) prints.add(print);
    }
    return prints;
  };

  // The index, per lesson: fingerprint -> the documents holding it; and text -> documents.
  const index = new Map(LESSONS.map((l) => [l, { docs: [], byPrint: new Map(), byText: new Map() }]));
  for (const d of docs) {
    const at = index.get(d.lesson);
    const n = at.docs.push(d) - 1;
    d.bags = bagsOf(d.shaders, kept, opts.order);
    for (const print of printsOf(d.shaders)) {
      const list = at.byPrint.get(print);
      if (list) list.push(n);
      else at.byPrint.set(print, [n]);
    }
    if (d.written !== null) at.byText.set(d.written, [...(at.byText.get(d.written) ?? []), n]);
  }
  for (const at of index.values()) {
    // A fingerprint most pages of the lesson hold tells none of them apart.
    if (at.docs.length >= opts.minHandinsForCommon)
      for (const [print, list] of at.byPrint) if (list.length / at.docs.length > opts.commonShare) at.byPrint.delete(print);
    at.counts = new Uint32Array(at.docs.length);
  }

  const matches = [];
  let scored = 0;
  for (const h of own) {
    for (const lesson of Object.keys(h.handin.sources)) {
      const at = index.get(lesson);
      if (!at?.docs.length) continue;
      const shaders = h.shaders.filter((s) => s.page === lesson);
      if (!shaders.some((s) => s.units.length)) continue;
      const written = writtenOf(shaders);
      const touched = [];
      for (const print of printsOf(shaders)) {
        for (const n of at.byPrint.get(print) ?? []) if (at.counts[n]++ === 0) touched.push(n);
      }
      const candidates = new Set(
        touched
          .filter((n) => at.counts[n] >= opts.minShared)
          .sort((a, b) => at.counts[b] - at.counts[a] || a - b)
          .slice(0, opts.candidates),
      );
      for (const n of touched) at.counts[n] = 0;
      const same = new Set(written === null ? [] : (at.byText.get(written) ?? []));
      for (const n of same) candidates.add(n);
      const bags = bagsOf(shaders, kept, opts.order);
      const found = [];
      for (const n of candidates) {
        scored++;
        const d = at.docs[n];
        const identical = same.has(n);
        const { score, shared } = scoreBags(bags, d.bags);
        if (!identical && !(score >= opts.minScore && score > 0)) continue;
        found.push({
          handin: h.handin,
          page: lesson,
          outside: { file: d.page.file, label: d.page.label, source: d.page.source ?? null, sources: { [lesson]: d.page.shaders } },
          score: identical ? 1 : score,
          identical,
          shared: (identical ? allShared(shaders, d.shaders) : shared).sort(byPlace),
          ...citationOf(h.handin.readmeSources, d.page),
        });
      }
      found.sort((a, b) => b.identical - a.identical || b.score - a.score || a.outside.file.localeCompare(b.outside.file));
      matches.push(...found.slice(0, opts.perPage));
    }
  }
  matches.sort(
    (a, b) =>
      CITATION_ORDER[a.citation] - CITATION_ORDER[b.citation] ||
      b.identical - a.identical ||
      b.score - a.score ||
      a.handin.id.localeCompare(b.handin.id),
  );
  return {
    matches,
    compared: { handins: handins.length, pages: outside.pages.length, skipped: outside.skipped },
    excluded: { kit: kit.size, common: common.size },
    scored,
    options: { commonShare: opts.commonShare, minScore: opts.minScore, perPage: opts.perPage },
    seconds: (performance.now() - started) / 1000,
  };
}
