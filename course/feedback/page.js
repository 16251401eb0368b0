// The feedback page a student gets back (through Moodle, or handed out): one self-contained
// HTML file per hand-in (no external file: the images the grader wrote to grading/images/ are
// inlined as data URLs, the style is inline), in Spanish or English. Per lesson page: the score, the
// compile errors as the grader reported them, the known mistake the page matches and what to check
// (the grader's diagnosis, readDiagnosis), and per scene the reference, the student's render and the
// difference side by side, a failing one saying which mistake it matches. Everything from the
// hand-in is escaped.
import fs from 'node:fs';
import { strings, formatNumber, formatPercent, mistakeNames, mistakeAdvice } from './i18n.js';
import { commentLines } from './summary.js';
import { withHint } from '../../js/glsl-habits.js';
import { escapeHtml as esc } from '../grade/report.js';
import { readDiagnosis } from '../grade/diagnosis-read.js';
import { lessonKey } from '../../lesson/pages.js';
import { lessonUrl, sceneParams } from '../../lesson/url.js';
import { sceneNote } from '../../lesson/scene-note.js';

const CSS = `
body { font: 15px/1.45 system-ui, sans-serif; margin: 0; color: #1d1d1f; background: #f4f4f6; }
main { max-width: 980px; margin: 0 auto; padding: 1.5rem; }
h1 { font-size: 1.5rem; margin: 0 0 .3rem; } h2 { font-size: 1.2rem; margin: 2rem 0 .5rem; border-bottom: 2px solid #c9c9d1; padding-bottom: .3rem; }
.who { color: #555; margin: 0 0 1rem; }
.total { font-size: 1.25rem; font-weight: 600; background: #fff; border: 1px solid #d8d8de; border-radius: 8px; padding: .8rem 1rem; }
.note { color: #666; font-size: 13px; }
.summary { background: #fff; border: 1px solid #d8d8de; border-radius: 8px; padding: .6rem 1rem; margin: .8rem 0; }
.summary p { margin: .25rem 0; }
.scene { background: #fff; border: 1px solid #d8d8de; border-radius: 8px; padding: .6rem .8rem; margin: .6rem 0; }
.scene h3 { font-size: 1rem; margin: 0 0 .2rem; display: flex; gap: .6rem; align-items: baseline; }
.badge { font-size: 12px; font-weight: 700; padding: .05rem .5rem; border-radius: 999px; }
.pass { background: #dcf3e2; color: #176a2c; } .fail { background: #fde2e2; color: #a1161b; }
.images { display: flex; gap: .6rem; flex-wrap: wrap; margin-top: .4rem; }
figure { margin: 0; text-align: center; font-size: 12px; color: #555; }
figure img, .missing { width: 220px; height: 220px; border: 1px solid #bbb; background: #707080; image-rendering: pixelated; display: block; }
.missing { display: flex; align-items: center; justify-content: center; background: #eee; color: #999; border-style: dashed; }
pre { background: #272822; color: #f8f8f2; padding: .6rem .8rem; border-radius: 6px; overflow-x: auto; font-size: 12.5px; }
.warn { background: #fff6d5; border-left: 4px solid #d6a300; padding: .3rem .6rem; margin: .3rem 0; font-size: 13px; }
.diagnosis { background: #eef3ff; border-left: 4px solid #3a5bd9; padding: .4rem .8rem; margin: .5rem 0; }
.where { background: #eef7ee; border-left: 4px solid #2e8540; padding: .4rem .8rem; font-size: 13px; }
a.open { font-size: 13px; font-weight: 400; margin-left: auto; }
details > summary { cursor: pointer; margin: .6rem 0; color: #334; }
.diagnosis p { margin: .2rem 0; } .matches { color: #2b3f9e; font-size: 13px; margin-top: .3rem; }
`;

function dataUrl(file) {
  if (!file || !fs.existsSync(file)) return null;
  return `data:image/png;base64,${fs.readFileSync(file).toString('base64')}`;
}

function figure(file, caption, t) {
  const src = dataUrl(file);
  const body = src ? `<img src="${src}" alt="${esc(caption)}">` : `<div class="missing">${esc(t.noImage)}</div>`;
  return `<figure>${body}<figcaption>${esc(caption)}</figcaption></figure>`;
}

// The lesson page of the student's kit with the scene, relative to the kit's folder (where the
// feedback page says to save itself), the inspector on the quantity the diagnosis names.
function sceneLink(page, scene, size, lang, inspect, t) {
  const href = lessonUrl('.', page, sceneParams(scene, { size, lang, inspect }));
  return `<a class="open" href="${esc(href)}" target="_blank" rel="noopener">${esc(t.openScene)} ↗</a>${inspect ? ` <span class="note">${esc(t.withInspector(inspect.inspect))}</span>` : ''}`;
}

function sceneBlock(page, scene, t, lang, diagnosis, size) {
  const badge = scene.pass ? `<span class="badge pass">${esc(t.pass)}</span>` : `<span class="badge fail">${esc(t.fail)}</span>`;
  const detail =
    scene.offShare !== null && scene.offShare !== undefined
      ? t.pixelsOff(formatPercent(scene.offShare, lang))
      : scene.trouble || scene.result === 'timed out'
        ? t.trouble
        : scene.result === 'shader does not compile'
          ? t.notCompiled
          : scene.pass
            ? ''
            : scene.result;
  const named = diagnosis?.matches.length && diagnosis.failing.includes(scene.name);
  const inspect = diagnosis?.failing.includes(scene.name) ? diagnosis.inspect : null;
  const note = sceneNote(scene.note, lang);
  const figures = [figure(scene.images?.reference, t.reference, t), figure(scene.images?.student, t.student, t)];
  if (!scene.pass) figures.push(figure(scene.images?.diff, t.difference, t));
  return `<section class="scene"><h3>${esc(scene.name)} ${badge} <span class="note">${esc(t.points)}: ${formatNumber(scene.points, lang)}${detail ? ` · ${esc(detail)}` : ''}</span> ${scene.params ? sceneLink(page, scene, size, lang, inspect, t) : ''}</h3>
${note ? `<div class="note">${esc(note)}</div>` : ''}
<div class="images">${figures.join('')}</div>${named ? `<div class="matches">${esc(t.looksLikeScene(mistakeNames(diagnosis, lang)))}</div>` : ''}</section>`;
}

// The page's diagnosis: the mistake it matches and what to check, or that none matches.
function diagnosisBlock(diagnosis, t, lang, asGiven) {
  if (asGiven) return `<div class="diagnosis"><p>${esc(t.asGiven)}.</p></div>`;
  if (!diagnosis) return '';
  if (!diagnosis.matches.length) return `<div class="diagnosis"><p>${esc(t.noKnownMistake)}.</p></div>`;
  const advice = mistakeAdvice(diagnosis, lang)
    .map((a) => `<p>${esc(a)}</p>`)
    .join('');
  return `<div class="diagnosis"><p><b>${esc(t.looksLike(mistakeNames(diagnosis, lang)))}</b></p>${advice}</div>`;
}

// A compile error's first line (the capture's describeShaderError: "fragment shader, line 57:")
// in the reader's words, as the lesson page says it; the message is the driver's own.
const localHead = (text, t) =>
  text.replace(/^(vertex|fragment) shader, line (\d+):/, (_, stage, line) => `${t.compileAt(stage, Number(line))}:`);

function pageBlock(page, result, t, lang, scenes) {
  // Shown as the grader reported them (at the student's lines, with the lines around quoted).
  const compile = result.compileErrors.length
    ? `<p><b>${esc(t.compileErrors)}</b></p>${result.compileErrors.map((e, i) => `<pre>${esc(withHint(localHead(e, t), result.shaderErrors?.[i], lang))}</pre>`).join('')}`
    : '';
  const problem = result.problem ? `<div class="warn">${esc(result.problem)}</div>` : '';
  const diagnosis = readDiagnosis(result);
  // The scene's parameters, from the grading's scene files, when the caller gave them.
  const withParams = (s) => ({ ...s, params: scenes?.pages[lessonKey(page)]?.find((x) => x.name === s.name)?.params });
  const block = (s) => sceneBlock(page, withParams(s), t, lang, diagnosis, scenes?.size);
  const failing = result.scenes.filter((s) => !s.pass).map(block);
  const passing = result.scenes.filter((s) => s.pass).map(block);
  const more = passing.length
    ? failing.length
      ? `<details><summary>${esc(t.passingScenes(passing.length))}</summary>${passing.join('\n')}</details>`
      : passing.join('\n')
    : '';
  return `<h2>${esc(page)}: ${formatNumber(result.score, lang)} / 100</h2>${problem}${compile}${diagnosisBlock(diagnosis, t, lang, result.asGiven)}${failing.join('\n')}${more}`;
}

/**
 * The page for one graded hand-in (an element of grade()'s `graded`): `people` are the names
 * it is for (a group's members), `lang` 'es' or 'en', `date` the text shown as when.
 */
export function feedbackHtml({ graded, people = [], lang, scenes = null, fileName = null, date = new Date().toISOString().slice(0, 10) }) {
  const t = strings(lang);
  const summary = commentLines(graded, lang, { onPage: !graded.rejected })
    .map((line) => `<p>${esc(line)}</p>`)
    .join('');
  const pages = graded.rejected
    ? ''
    : Object.entries(graded.pages)
        .map(([page, result]) => pageBlock(page, result, t, lang, scenes))
        .join('\n');
  const warnings = (graded.warnings ?? []).map((w) => `<div class="warn">${esc(w)}</div>`).join('');
  const total = graded.rejected
    ? ''
    : `<div class="total">${esc(t.total(formatNumber(graded.total, lang)))}</div><p class="note">${esc(t.totalNote)}</p>`;
  return `<!DOCTYPE html>
<html lang="${lang}"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>${esc(t.title)}</title><style>${CSS}</style></head>
<body><main>
<h1>${esc(t.title)}</h1>
<p class="who">${esc(people.join(', '))}</p>
${total}
<div class="summary">${summary}</div>
${warnings ? `<p><b>${esc(t.warnings)}</b></p>${warnings}` : ''}
${scenes && !graded.rejected ? `<p class="where">${esc(t.whereToSave(fileName ?? t.thisFile))}</p>` : ''}
${pages}
<p class="note">${esc(t.generated(date))}</p>
</main></body></html>
`;
}
