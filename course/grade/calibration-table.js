// The calibration's figures as the grader's README shows them: per setup, the largest figure of a
// correct page and the smallest of a wrong variant in the scenes meant to catch it, against the
// limits the self-check applies there, and the margins either way.
const percent = (x) => `${(100 * x).toFixed(3)}%`;
const worst = (list, pick, by) => list.reduce((a, b) => (a === null || by(pick(b), pick(a)) ? b : a), null);

/** Per engine: the worst correct page and the best-hidden wrong variant, against the limits. */
export function calibrationSummary(rows) {
  return [...new Set(rows.map((r) => r.engine))].map((engine) => {
    const mine = rows.filter((r) => r.engine === engine);
    const correct = mine.filter((r) => r.correct);
    const wrong = mine.filter((r) => !r.correct && r.meant);
    const maxCorrect = worst(
      correct,
      (r) => r.offShare,
      (a, b) => a > b,
    );
    const minWrong = worst(
      wrong,
      (r) => r.offShare,
      (a, b) => a < b,
    );
    const maxCorrectMean = worst(
      correct,
      (r) => r.meanDiff,
      (a, b) => a > b,
    );
    const minWrongMean = worst(
      wrong,
      (r) => r.meanDiff,
      (a, b) => a < b,
    );
    const limits = mine[0].limits;
    // How far each page is from its verdict: a correct one passes both limits, a wrong one fails
    // either (compareFor), so its margin is the larger of its two ratios.
    const below = (r) => Math.min(limits.maxOffShare / r.offShare, limits.maxMeanDiff / r.meanDiff);
    const above = (r) => Math.max(r.offShare / limits.maxOffShare, r.meanDiff / limits.maxMeanDiff);
    return {
      engine,
      limits,
      margins: { correct: Math.min(...correct.map(below)), wrong: Math.min(...wrong.map(above)) },
      maxCorrect,
      minWrong,
      maxCorrectMean,
      minWrongMean,
      correctFailing: correct.filter((r) => !r.pass),
      wrongPassing: wrong.filter((r) => r.pass),
    };
  });
}

/** The markdown table of calibrationSummary, then the failing rows. */
export function calibrationTable(rows) {
  const summary = calibrationSummary(rows);
  const name = (r) => `${r.page}/${r.scene} ${r.candidate}`;
  const lines = [
    `| setup | renderer | largest off-share, correct | smallest off-share, wrong (scenes meant to catch it) | limit | largest mean diff, correct | smallest mean diff, wrong | limit | margin correct / wrong |`,
    '|---|---|---|---|---:|---|---|---:|---|',
    ...summary.map(
      ({ limits, ...s }) =>
        `| ${s.engine} | ${limits.across ? 'other: across renderers' : "references': grader's rule"} | ${percent(s.maxCorrect.offShare)} (${name(s.maxCorrect)}) | ${percent(s.minWrong.offShare)} (${name(s.minWrong)}) | ${percent(limits.maxOffShare)} | ` +
        `${s.maxCorrectMean.meanDiff.toFixed(3)} (${name(s.maxCorrectMean)}) | ${s.minWrongMean.meanDiff.toFixed(3)} (${name(s.minWrongMean)}) | ${limits.maxMeanDiff} | ` +
        `${Number.isFinite(s.margins.correct) ? `${s.margins.correct.toFixed(1)}×` : '∞'} / ${s.margins.wrong.toFixed(1)}× |`,
    ),
  ];
  for (const s of summary) {
    for (const r of s.correctFailing)
      lines.push(`- ${s.engine}: correct ${name(r)} FAILS: ${percent(r.offShare)} off, mean ${r.meanDiff.toFixed(3)}`);
    for (const r of s.wrongPassing)
      lines.push(`- ${s.engine}: wrong ${name(r)} PASSES: ${percent(r.offShare)} off, mean ${r.meanDiff.toFixed(3)}`);
  }
  return lines.join('\n');
}
