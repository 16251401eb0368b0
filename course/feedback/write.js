// The feedback pages of a grading, one per graded hand-in, in grading/feedback/, each named by
// its group as the hand-in is (`VID_practica03_Grupo07.html`), or as the caller names it (a
// Moodle download's participant): what the instructor hands out when there is no Moodle
// worksheet to match hand-ins with participants (the Moodle round trip's writeFeedbackFiles lays them out
// for Moodle's upload instead).
import fs from 'node:fs';
import path from 'node:path';
import { handinFileName } from '../../lesson/naming.js';
import { feedbackHtml } from './page.js';

export const FEEDBACK_NAMES = { es: 'practica03-retroalimentacion.html', en: 'practica03-feedback.html' };

/** A hand-in's page name without `.html`: its group's hand-in name, else its file's name. */
export function feedbackBaseName(graded) {
  if (graded.group !== null && graded.group !== undefined) return handinFileName(graded.group).replace(/\.zip$/i, '');
  return path.basename(graded.file).replace(/\.zip$/i, '') || graded.id;
}

/**
 * Writes a page per element of `graded` (grade()'s) into `dir`, emptied first; `people(graded)`
 * names whom each is for, `scenes` the grading's (grade()'s: the scene links), `name(graded)` its file name without `.html` (feedbackBaseName by
 * default; a second page of one name gets `-2`, ...). Returns `dir`.
 */
export function writeFeedbackPages({ dir, graded, lang, people, scenes = null, name = feedbackBaseName }) {
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  const used = new Set();
  for (const g of graded) {
    const base = name(g).replace(/[/\\:*?"<>|\0]/g, '_');
    let file = `${base}.html`;
    for (let n = 2; used.has(file.toLowerCase()); n++) file = `${base}-${n}.html`;
    used.add(file.toLowerCase());
    fs.writeFileSync(path.join(dir, file), feedbackHtml({ graded: g, people: people(g), lang, scenes, fileName: file }));
  }
  return dir;
}
