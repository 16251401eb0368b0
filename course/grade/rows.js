// The rows of grades.csv, the run's last step: each hand-in's `reason`, for the instructor, in
// English (per page what went wrong, and for a page that compiles but fails scenes, those scenes
// and the known mistakes they match (createDiagnosis), in part with what else differs, or that
// none does; a page that does not compile because of a GLSL ES 1.00 habit says which, from the
// errors' data, their hint), and the CSV text itself.
import fs from 'node:fs';
import { stringify } from 'csv-stringify/sync';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { errorHints } from '../../js/glsl-habits.js';

/** `"a"`, `"a" + "b"` for a pair, joined by "or" when several match alike. */
export function matchText(diagnosis, lang = 'en') {
  return diagnosis.matches.map((pair) => pair.map((m) => `"${m.name[lang]}"`).join(' + ')).join(' or ');
}

/** What the reason says of one graded page (gradePage's result), or '' when nothing. */
export function pageReason(page, r) {
  if (r.problem) return r.problem;
  if (r.compileErrors.length) {
    const hints = errorHints(r.shaderErrors, 'en');
    return `${page}: shader does not compile${hints.length ? ` — ${hints.join(' ')}` : ''}`;
  }
  const parts = [];
  const troubled = r.scenes.filter((s) => s.trouble);
  if (troubled.length) parts.push(`${page}: ${troubled.map((s) => s.name).join(', ')} ${troubled[0].result}`);
  const failing = r.scenes.filter((s) => !s.pass && s.offShare !== null && s.offShare !== undefined).map((s) => s.name);
  if (failing.length) {
    const scenes = failing.join(', ');
    const d = r.diagnosis;
    if (r.asGiven) parts.push(`${page}: ${r.score} — its shaders are the kit's as given (not done); fails ${scenes}`);
    else if (d?.matches.length && !d.partial) parts.push(`${page}: ${r.score} — matches ${matchText(d)} on ${scenes}`);
    else if (d?.matches.length)
      parts.push(
        `${page}: ${r.score} — partly matches ${matchText(d)}, and ${d.rest?.text.en ?? 'something else differs too'}; fails ${scenes}`,
      );
    else if (d)
      parts.push(`${page}: ${r.score} — no known mistake matches${d.rest ? `; differs: ${d.rest.where.en}` : ''}; fails ${scenes}`);
    else parts.push(`${page}: ${r.score} — fails ${scenes}`);
    // Load-dependent, as a scene that timed out is: said as trouble, never as a mistake (not) found.
    if (r.diagnosisTrouble) parts.push(`${page}: known mistakes not searched, a drawing of them ${r.diagnosisTrouble}`);
  }
  return parts.join('; ');
}

/** The whole reason of one graded hand-in: its rejection, else each page's, then the warnings. */
export function reasonOf(graded) {
  if (graded.rejected) return graded.rejected;
  return [
    ...Object.entries(graded.pages)
      .map(([page, r]) => pageReason(page, r))
      .filter(Boolean),
    ...graded.warnings,
  ].join('; ');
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

/**
 * Gives each of `graded` (the run's hand-ins, in order) its `reason` (reasonOf; the report and
 * the feedback show it too), writes their rows to `file` as grades.csv and returns the rows:
 * [{ file, group, total, reason, pages: { phong: score, ... } }].
 */
export function writeGrades(file, graded) {
  const rows = graded.map((g) => {
    g.reason = reasonOf(g);
    const pages = Object.fromEntries(LESSONS.map((p) => [lessonKey(p), g.pages[p]?.score ?? 0]));
    return { file: g.file, group: g.group, total: g.total, reason: g.reason, pages };
  });
  fs.writeFileSync(file, gradesCsv(rows));
  return rows;
}
