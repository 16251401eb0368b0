// Scores (README "Grading metric"): a scene is worth its points when its render passes the image
// comparison, nothing otherwise; a page scores the share of its points passed (so partial credit
// is proportional to the scenes a solution gets right), and the total is the mean of the lesson
// pages, each page weighing the same; both are rounded to one decimal.
const round1 = (x) => Math.round(x * 10) / 10;

/** 0-100 for one page: [{ points, pass }]. A page with no scenes scores 0. */
export function pageScore(scenes) {
  const total = scenes.reduce((sum, s) => sum + s.points, 0);
  if (total === 0) return 0;
  return round1((100 * scenes.reduce((sum, s) => sum + (s.pass ? s.points : 0), 0)) / total);
}

/** 0-100 over the lesson pages that have scenes: { phong: 80, ... }. */
export function totalScore(pageScores) {
  const values = Object.values(pageScores);
  return values.length ? round1(values.reduce((a, b) => a + b, 0) / values.length) : 0;
}
