// The worksheet's feedback comment for one hand-in: the feedback summary's commentLines as
// Moodle stores them. Moodle keeps the comment as HTML (mod/assign/feedback/comments/locallib.php,
// set_editor_text() with FORMAT_HTML), so the lines are joined by <br> and every text is escaped.
// A hand-in that could not be read out of the instructor's download (the bulk-download reader) is
// not the student's fault: its comment says so in the student's language, not the grader's reason.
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

// Moodle zipped the file it stored, so an entry that fails its check was damaged on the way.
const UNREAD = {
  es: {
    why: 'el archivo no se pudo leer de la descarga de Moodle del profesor (se dañó en la descarga, no en lo que entregaste)',
    comment:
      'Sin nota todavía: tu archivo no se pudo leer de la descarga de Moodle del profesor (se dañó en la descarga, no en lo que entregaste). El profesor lo revisará contigo.',
  },
  en: {
    why: "the file could not be read from the instructor's Moodle download (it was damaged in the download, not in what you handed in)",
    comment:
      "No grade yet: your file could not be read from the instructor's Moodle download (it was damaged in the download, not in what you handed in). The instructor will check it with you.",
  },
};

/** Why a hand-in the download did not give back was not graded, for the student's feedback page. */
export function unreadReason(lang) {
  strings(lang);
  return UNREAD[lang].why;
}

/** The comment for a hand-in the download did not give back. */
export function unreadHtml(lang) {
  strings(lang);
  return escapeHtml(UNREAD[lang].comment);
}
