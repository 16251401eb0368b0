// What one graded hand-in got, in a few lines a student reads: the total, then per lesson page
// its points, the scenes that failed and why, and the compile errors at their lines. Built from
// the grader's results (a graded page's pages[page].scenes[] with pass, offShare and
// trouble; shaderErrors as { stage, line, message, hint }; the known mistake the page matches,
// the grader's diagnosis), never from the words of its messages. The
// feedback page (feedbackHtml) shows them above the scenes; Moodle's worksheet
// comment (the round trip's commentHtml) is the same lines.
import { strings, formatNumber, formatPercent, mistakeNames, mistakeAdvice } from './i18n.js';
import { readDiagnosis } from '../grade/diagnosis-read.js';
import { errorHints } from '../../js/glsl-habits.js';

const MAX_SCENES = 5; // failing scenes named per page; the feedback page lists them all
const MAX_ERRORS = 2; // compile errors quoted per page
const MAX_MESSAGE = 160;

const short = (text) => (text.length > MAX_MESSAGE ? `${text.slice(0, MAX_MESSAGE - 1)}…` : text);

/** Why a scene failed, in the student's language, from the scene's fields. */
function sceneWhy(scene, t, lang) {
  if (scene.offShare !== null && scene.offShare !== undefined) return t.pixelsOff(formatPercent(scene.offShare, lang));
  // `trouble`: the grader's flag for a scene that hung or crashed twice (set where a page is graded).
  if (scene.trouble || scene.result === 'timed out') return t.trouble;
  return null;
}

/** The diagnosis of a failing page as a sentence or two: the mistake named and what to check. */
function diagnosisText(diagnosis, t, lang, asGiven) {
  if (asGiven) return `. ${t.asGiven}`;
  if (!diagnosis) return '';
  if (!diagnosis.matches.length) return `. ${t.noKnownMistake}`;
  return `. ${t.looksLike(mistakeNames(diagnosis, lang))}. ${mistakeAdvice(diagnosis, lang).join(' ')}`;
}

/** The page's compile errors as { stage, line, message }: the grader's structured ones when it keeps them. */
export function structuredErrors(page) {
  return Array.isArray(page.shaderErrors) ? page.shaderErrors.filter((e) => e && Number.isInteger(e.line)) : [];
}

/**
 * The lines (plain text) for one graded hand-in, in `lang`. `onPage`: for the feedback page
 * itself, which shows the total above and the compile errors below.
 */
export function commentLines(graded, lang, { onPage = false } = {}) {
  const t = strings(lang);
  if (graded.rejected) return [t.rejected(graded.rejected)];
  const lines = onPage ? [] : [t.total(formatNumber(graded.total, lang))];
  for (const [page, result] of Object.entries(graded.pages)) {
    const points = result.scenes.reduce((sum, s) => sum + s.points, 0);
    const got = result.scenes.reduce((sum, s) => sum + (s.pass ? s.points : 0), 0);
    let line = t.page(page, formatNumber(result.score, lang), formatNumber(got, lang), formatNumber(points, lang));
    if (result.problem) line += `. ${short(result.problem)}`;
    else if (result.compileErrors.length) {
      const errors = structuredErrors(result);
      const quoted = errors.slice(0, MAX_ERRORS).map((e) => `${t.compileAt(e.stage, e.line)}: ${short(String(e.message).trim())}`);
      line += `. ${t.notCompiled}: ${quoted.length ? quoted.join('; ') : onPage ? t.seeBelow : t.seeFeedback}`;
      if (errors.length > MAX_ERRORS) line += ` (${t.more(errors.length - MAX_ERRORS)})`;
      // What a GLSL ES 1.00 habit behind them means, in the student's language.
      for (const hint of errorHints(result.shaderErrors, lang)) line += `. ${hint}`;
    } else {
      const failing = result.scenes.filter((s) => !s.pass && sceneWhy(s, t, lang) !== null);
      const untried = result.scenes.filter((s) => !s.pass && sceneWhy(s, t, lang) === null);
      if (failing.length) {
        const named = failing.slice(0, MAX_SCENES).map((s) => `${s.name} (${sceneWhy(s, t, lang)})`);
        if (failing.length > MAX_SCENES) named.push(t.more(failing.length - MAX_SCENES));
        line += `. ${t.failing}: ${named.join(', ')}`;
      }
      if (untried.length) line += `. ${t.skipped}: ${untried.map((s) => s.name).join(', ')}`;
      line += diagnosisText(readDiagnosis(result), t, lang, result.asGiven && failing.length > 0);
    }
    lines.push(`${line}.`.replace(/\.\.$/, '.'));
  }
  return lines;
}
