// The `reason` cell of grades.csv (and of report.html's table), for the instructor, in English:
// per page what went wrong, and for a page that compiles but fails scenes, those scenes and the
// known mistakes they match (createDiagnosis), in part with what else differs, or that none does.
// A page that does not compile because of a GLSL ES 1.00 habit says which, from the errors' data
// (their hint).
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
    if (d?.matches.length && !d.partial) parts.push(`${page}: ${r.score} — matches ${matchText(d)} on ${scenes}`);
    else if (d?.matches.length)
      parts.push(
        `${page}: ${r.score} — partly matches ${matchText(d)}, and ${d.rest?.text.en ?? 'something else differs too'}; fails ${scenes}`,
      );
    else if (d)
      parts.push(`${page}: ${r.score} — no known mistake matches${d.rest ? `; differs: ${d.rest.where.en}` : ''}; fails ${scenes}`);
    else parts.push(`${page}: ${r.score} — fails ${scenes}`);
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
