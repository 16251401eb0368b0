// The worksheet's feedback comment for one hand-in: the lines of course/feedback/summary.js as
// Moodle stores them. Moodle keeps the comment as HTML (mod/assign/feedback/comments/locallib.php,
// set_editor_text() with FORMAT_HTML), so the lines are joined by <br> and every text is escaped.
import { strings } from '../feedback/i18n.js';
import { commentLines } from '../feedback/summary.js';
import { escapeHtml } from '../grade/report.js';

/** The comment as Moodle stores it: escaped lines joined by <br>. */
export function commentHtml(graded, lang) {
  return commentLines(graded, lang).map(escapeHtml).join('<br>');
}

/** The comment for a participant with several hand-ins: none is chosen for them. */
export function severalHtml(count, lang) {
  return escapeHtml(strings(lang).several(count));
}
