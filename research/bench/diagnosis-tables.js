// The diagnosis benchmark's tables, as Markdown (the catalogue's cases and the real hand-ins').
import { explains, RESIDUAL_OFF, RESIDUAL_SHARE } from '../../course/grade/explain.js';
import { judge } from './diagnosis.js';

const table = (head, rows) =>
  [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');

/** Page by page: the verdict and the tags expected, what the reason names, agree. */
export function realTable(rows) {
  const body = rows.map((r) => [
    r.handin,
    r.page,
    `${r.expected} (${r.score})`,
    r.tags.join(' + ') || '—',
    r.named.join(' + ') + (r.partial ? ' (part)' : '') || '—',
    r.agree ? 'yes' : 'NO',
  ]);
  const failing = rows.filter((r) => r.expected === 'fail' && r.got === 'fail');
  const summary = `${rows.filter((r) => r.got === r.expected).length}/${rows.length} verdicts agree; ${failing.filter((r) => r.agree).length}/${failing.length} failing pages told each of their mistakes`;
  return `${table(['hand-in', 'page', 'verdict (score)', 'tags expected', 'named', 'agree'], body)}\n\n${summary}`;
}

/** Each case of the catalogue bench: the set made, the set named, the judgement. */
export function casesTable(cases) {
  return table(
    ['made', 'named', 'verdict', 'judged'],
    cases.map((c) => [
      c.truth.join(' + '),
      (c.alternatives?.length > 1 ? c.alternatives.map((a) => a.join(' + ')).join(' or ') : c.named.join(' + ')) || '—',
      c.verdict,
      c.judged,
    ]),
  );
}

/**
 * The confusion table, then the combinations' share named right of those a public scene can
 * decide: a smaller set drawing the very images of the set made (within the grading metric, on
 * every public scene) is a case no image decides, as the catalogue's INDISTINCT and EQUIVALENT
 * are, so it is said apart, neither right nor missed.
 */
export function confusionTable(rows) {
  const add = (a, r) => Object.fromEntries(Object.keys(a).map((k) => [k, a[k] + r[k]]));
  const zero = { cases: 0, right: 0, same: 0, part: 0, wrong: 0, none: 0 };
  const all = rows.reduce(add, zero);
  const combos = rows.filter((r) => r.kind !== 'single').reduce(add, zero);
  const decided = combos.cases - combos.same;
  const share = decided ? ((100 * combos.right) / decided).toFixed(0) : '—';
  const body = table(
    ['made', 'cases', 'named right', 'no public scene tells (fewer, same render)', 'a part named', 'wrong', 'nothing named'],
    [...rows, { kind: 'all', ...all }].map((r) => [r.kind, r.cases, r.right, r.same, r.part, r.wrong, r.none]),
  );
  return `${body}\n\nCombinations: ${combos.right} of ${combos.cases} named right, ${combos.wrong} wrong; ${combos.same} that no public scene tells from a smaller set; ${combos.right} of the ${decided} a scene decides (${share} %).`;
}

/**
 * Precision (right of named as explained; "a part as all": a right set short of a member) and recall (right of all) of the "explained" decision at other
 * thresholds, on the sets the search found (the search stops when a set explains, so a looser
 * threshold would have stopped no later: the table is exact for the looser, a bound for the tighter).
 */
export function thresholdTable(cases) {
  const rows = [];
  for (const off of [0.005, RESIDUAL_OFF, 0.02, 0.05])
    for (const share of [0.1, RESIDUAL_SHARE, 0.5]) {
      let right = 0;
      let wrong = 0;
      let short = 0;
      let all = 0;
      for (const c of cases.filter((x) => x.judged !== 'passes')) {
        all++;
        if (!c.named.length || !c.residual) continue;
        const failing = new Set(c.failing);
        if (!explains(c.residual, c.difference, failing, { off, share })) continue;
        const j = judge(
          {
            verdict: 'explained',
            set: c.named.map((id) => ({ id })),
            alternatives: c.alternatives?.map((set) => set.map((id) => ({ id }))),
          },
          c.truth.map((id) => ({ id })),
        );
        if (j === 'right') right++;
        else if (j === 'wrong') wrong++;
        else short++;
      }
      const mark = off === RESIDUAL_OFF && share === RESIDUAL_SHARE ? ' (chosen)' : '';
      const named = right + wrong + short;
      rows.push([
        `${(100 * off).toFixed(1)}%`,
        share,
        right,
        short,
        wrong,
        named ? (right / named).toFixed(3) : '—',
        (right / all).toFixed(3) + mark,
      ]);
    }
  return table(
    ['residual off at most', 'residual mean at most × difference', 'right', 'a part as all', 'wrong', 'precision', 'recall'],
    rows,
  );
}
