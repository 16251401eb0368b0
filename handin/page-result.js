// What the hand-in page shows of one lesson page it checked: whether the page started and its
// shaders compiled, the compile errors as the lesson page itself shows them, the page's lint
// warnings, and the edits made outside the shaders (which the grader does not take).
import { lessonKey } from '../lesson/pages.js';
import { describeChanges } from '../lesson/line-diff.js';
import { compiles, describeShaderError } from '../lesson/capture.js';
import { withHint } from '../js/glsl-habits.js';
import { el } from './elements.js';

/** Whether a page started and its shaders compiled: lab.shaderErrors, as data. */
export const ran = (compiled) => !compiled.failure && compiles(compiled);

/**
 * The section of `page`: `compiled` (what opening it recorded, its text included), `changes`
 * (outside its shaders); `t` the self-check's words, `pageWords` the lesson pages', in `lang`.
 */
export function pageResult(page, compiled, changes, { t, pageWords, lang }) {
  const box = el('section', { className: 'page', id: `page-${lessonKey(page)}` }, el('h3', { textContent: page }));
  if (compiled.failure) box.append(el('p', { className: 'bad', textContent: `✗ ${compiled.failure}` }));
  else if (!ran(compiled)) {
    box.append(el('p', { className: 'bad', textContent: t.notCompiled }));
    // As the lesson page shows them: its heading, the line in the HTML file, the lines around, and
    // the hint of a GLSL ES 1.00 habit that explains the error.
    for (const e of compiled.shaderErrors) {
      const stage = e.stage === 'link' ? 'vertex/fragment' : e.stage;
      box.append(
        el('p', { className: 'bad', textContent: pageWords('shaderError', { stage, file: page }) }),
        el('pre', {
          className: 'error',
          textContent: withHint(describeShaderError(e, compiled.text, { lineWord: t.lineWord }), e, lang),
        }),
      );
    }
  } else box.append(el('p', { className: 'good', textContent: t.compiles }));
  for (const w of compiled.warnings ?? []) box.append(el('pre', { className: 'lint', textContent: w }));
  if (changes?.length) box.append(el('p', { className: 'warn', textContent: t.changes(describeChanges(changes)) }));
  return box;
}
