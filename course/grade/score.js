// From scene results to grades (README "Grading metric"): a scene is worth its points when its
// render passes the image comparison, nothing otherwise; a page scores the share of its points
// passed (so partial credit is proportional to the scenes a solution gets right), and the
// total is the mean of the lesson pages, each page weighing the same.
import { stringify } from 'csv-stringify/sync';
import { LESSONS, lessonKey } from '../../lesson/pages.js';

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

/** The CSV columns, in order: file, group, total, one per lesson page, reason. */
export const CSV_COLUMNS = ['file', 'group', 'total', ...LESSONS.map(lessonKey), 'reason'];

/**
 * grades.csv text: a header and one row per hand-in, rows as { file, group, total, pages, reason },
 * by csv-stringify. File names and reasons come from students and grades.csv is opened in
 * spreadsheets, so a cell one would run as a formula gets a leading quote (`escape_formulas`,
 * after OWASP's "CSV Injection").
 */
export function gradesCsv(rows) {
  const records = rows.map((row) => [
    row.file,
    row.group ?? '',
    row.total,
    ...LESSONS.map((p) => row.pages[lessonKey(p)] ?? 0),
    row.reason,
  ]);
  // quote_record_delimiter: a cell holding a lone CR is quoted too (spreadsheets end a row there).
  return stringify([CSV_COLUMNS, ...records], { record_delimiter: 'unix', quote_record_delimiter: true, escape_formulas: true });
}
