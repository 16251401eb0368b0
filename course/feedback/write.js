// The feedback pages of a grading, one per graded hand-in, in grading/feedback/ as
// `<id>-practica03-retroalimentacion.html` (or `-feedback.html` in English): what the instructor
// hands out when there is no Moodle worksheet to match hand-ins with participants
// (course/moodle/feedback-files.js lays them out for Moodle's upload instead).
import fs from 'node:fs';
import path from 'node:path';
import { feedbackHtml } from './page.js';

export const FEEDBACK_NAMES = { es: 'practica03-retroalimentacion.html', en: 'practica03-feedback.html' };

/**
 * Writes a page per element of `graded` (grade()'s) into `dir`, emptied first; `people(graded)`
 * names whom each is for. Returns `dir`.
 */
export function writeFeedbackPages({ dir, graded, lang, people }) {
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  for (const g of graded)
    fs.writeFileSync(path.join(dir, `${g.id}-${FEEDBACK_NAMES[lang]}`), feedbackHtml({ graded: g, people: people(g), lang }));
  return dir;
}
