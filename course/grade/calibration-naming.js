// What the self-check names across renderers (the calibration's second question): each known
// mistake, and sets of them made together, drawn in every setup and named from the signatures the
// kit builder makes of the references' renders, as the hand-in page names them (lookalikes, under
// the limits it judged the scenes by). An entry the catalogue cannot tell from another
// (INDISTINCT's `same`) counts as named when either is.
import { decodeSignatures } from '../../lesson/signature.js';
import { lookalikes, namedIds } from '../../lesson/lookalike-search.js';
import { INDISTINCT } from '../mistakes/catalogue.js';
import { signatureFile } from '../kit/self-check.js';

/** The kit's signatures of `page`, decoded, from calibrate's drawn singles and its references (by "key/scene"). */
export function pageSignatures(page, drawn, references) {
  const images = new Map();
  for (const { candidate, scene, image } of drawn) {
    if (candidate.correct || candidate.truth.length !== 1) continue;
    if (!images.has(candidate)) images.set(candidate, {});
    images.get(candidate)[scene.name] = image;
  }
  const key = page.replace(/\.html$/, '');
  const refs = { [page]: {} };
  for (const [id, image] of Object.entries(references)) if (id.startsWith(`${key}/`)) refs[page][id.slice(key.length + 1)] = { image };
  const file = signatureFile(
    [...images].map(([candidate, imgs]) => ({ mistake: candidate.truth[0], images: imgs })),
    refs,
  );
  // Through JSON, as the hand-in page reads the kit's file.
  return decodeSignatures(JSON.parse(JSON.stringify(file)).pages[key]);
}

const canonical = (id) => INDISTINCT[id]?.same ?? id;

/** 'right' | 'part' | 'wrong' | 'none' | 'passes': what the self-check named (namedIds) against the set made. */
export function judgeNaming(named, truth) {
  if (named === null) return 'passes';
  if (!named.length) return 'none';
  const made = new Set(truth.map(canonical));
  // A group ("A or B") is right when every name in it is one mistake made, or when one of the sets
  // the catalogue declares draws the same ("… or B + C") is mistakes made; the groups right cover
  // the set made, or a part of it.
  const covered = new Set();
  for (const group of named) {
    const singles = new Set(group.filter((o) => !o.includes('+')).map(canonical));
    const sets = group.filter((o) => o.includes('+')).map((o) => o.split('+').map(canonical));
    const set = sets.find((o) => o.every((id) => made.has(id)));
    const one = singles.size === 1 && made.has([...singles][0]) ? [...singles] : null;
    if (!set && !one) return 'wrong';
    for (const id of set ?? one) covered.add(id);
  }
  return covered.size === made.size ? 'right' : 'part';
}

/** One naming row: { engine, page, candidate, truth (ids), named (namedIds), verdict (judgeNaming), distance, results (the page's scenes, as lookalikes read them) }. */
export function nameCandidate({ engine, page, candidate, results, signatures, limits }) {
  const found = lookalikes({ entries: signatures, results, limits });
  const truth = candidate.truth.map((m) => m.id);
  const named = found && namedIds(found);
  return {
    engine,
    page,
    candidate: candidate.name,
    truth,
    named,
    verdict: judgeNaming(named, truth),
    distance: found?.[0]?.distance ?? null,
    results,
  };
}

/** Per setup: { engine, singles: { right, total, misses }, sets: { verdict: count }, setTotal }. */
export function namingSummary(rows) {
  return [...new Set(rows.map((r) => r.engine))].map((engine) => {
    const mine = rows.filter((r) => r.engine === engine);
    // An entry that fails no scene in a setup cannot be named there: it is counted apart.
    const singles = mine.filter((r) => r.truth.length === 1);
    const sets = mine.filter((r) => r.truth.length > 1);
    const count = (list) =>
      Object.fromEntries(['right', 'part', 'none', 'wrong', 'passes'].map((v) => [v, list.filter((r) => r.verdict === v).length]));
    return {
      engine,
      singles: count(singles),
      singleTotal: singles.length,
      misses: singles.filter((r) => r.verdict !== 'right'),
      sets: count(sets),
      setTotal: sets.length,
      setMisses: sets.filter((r) => r.verdict === 'wrong'),
    };
  });
}

const said = (r) => `${r.candidate} → ${r.named === null ? 'passes' : r.named.map((g) => g.join(' or ')).join(' + ') || 'nothing'}`;

/** The markdown table of namingSummary, then every entry not named as itself and every set named wrong. */
export function namingTable(rows) {
  const summary = namingSummary(rows);
  const c = (n) => `${n.right} / ${n.part} / ${n.none} / ${n.wrong} / ${n.passes}`;
  const lines = [
    '| setup | entries named as themselves | entries: right / part / none / wrong / pass | sets of 2-3: right / part / none / wrong / pass |',
    '|---|---|---|---|',
    ...summary.map((s) => `| ${s.engine} | ${s.singles.right} of ${s.singleTotal} | ${c(s.singles)} | ${c(s.sets)} (of ${s.setTotal}) |`),
  ];
  for (const s of summary) {
    for (const r of s.misses) lines.push(`- ${s.engine}: entry ${said(r)}`);
    for (const r of s.setMisses) lines.push(`- ${s.engine}: set ${said(r)}`);
  }
  return lines.join('\n');
}
