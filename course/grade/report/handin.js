// One section per hand-in: its readme (on demand), warnings, and per page the score, the compile
// errors at the student's lines, the known mistake it looks like, and its failing scenes, each
// with the reference, the hand-in's render and the difference (a click enlarges them side by
// side) and a link that reopens the scene on the lesson page; the passing scenes on demand.
import { lessonKey } from '../../../lesson/pages.js';
import { readDiagnosis } from '../diagnosis-read.js';
import { formatNumber, formatPercent, mistakeNames } from '../../feedback/i18n.js';
import { sceneNote } from '../../../lesson/scene-note.js';
import { escapeHtml as esc, relativeUrl, relativePath } from './html.js';
import { elsewhereBox } from './outside.js';
import { withHint } from '../../../js/glsl-habits.js';

function thumb(src, caption) {
  if (!src) return `<span class="missing" title="${esc(caption)}">—</span>`;
  return `<img src="${src}" alt="${esc(caption)}" title="${esc(caption)}" loading="lazy" width="128" height="128">`;
}

// The scene's images: thumbnails for a failing scene, a button for a passing one (the page then
// holds no image of the passing scenes until one is asked for); a click on either shows them
// large, side by side, under the captions the dialog holds (the report's inline script reads
// data-img: the reference's, the hand-in's and the difference's addresses, '-' for none).
function images(s, ctx, title, label = ctx.t.showImages) {
  const { t } = ctx;
  const files = [s.images?.reference, s.images?.student, ...(s.pass ? [] : [s.images?.diff])];
  const srcs = files.map((file) => (file ? relativeUrl(ctx.out, file) : null));
  const data = `data-title="${esc(title)}" data-img="${esc(srcs.map((src) => src ?? '-').join(' '))}" title="${esc(t.enlarge)}"`;
  if (s.pass) return `<button type="button" class="zoom show" ${data}>${esc(label)}</button>`;
  return `<button type="button" class="zoom" ${data}>${srcs.map((src, i) => thumb(src, [t.reference, t.student, t.difference][i])).join('')}</button>`;
}

/** The link that opens `page` with the scene `name` of the grading, and the inspector on `inspect`. */
function openLink(page, name, inspect, ctx) {
  const { t } = ctx;
  const href = ctx.sceneUrl(page, name, inspect);
  if (!href) return '';
  const title = inspect ? `${t.openTitle}, ${t.inspectTitle(inspect.inspect)}` : t.openTitle;
  return `<a class="open" href="${esc(href)}" target="_blank" rel="noopener" title="${esc(title)}">${esc(t.open)} ↗</a>`;
}

function sceneRow(page, s, diagnosis, g, ctx) {
  const { t, lang } = ctx;
  const inspect = diagnosis?.failing.includes(s.name) ? diagnosis.inspect : null;
  // The grader's own words for a scene it could not compare stay as they are (they name the step).
  const known = { 'shader does not compile': t.notCompiled, 'timed out': t.trouble };
  const verdict = s.pass ? t.pass : s.offShare !== null && s.offShare !== undefined ? t.fail : (known[s.result] ?? (s.result || t.fail));
  const cls = s.pass ? 'pass' : s.trouble ? 'trouble' : 'fail';
  const title = `${ctx.groupLabel(g)} · ${lessonKey(page)} · ${s.name}`;
  return `<tr><td><b>${esc(s.name)}</b> ${openLink(page, s.name, inspect, ctx)}<div class="note">${esc(sceneNote(s.note, lang))}</div></td>
<td class="num">${esc(formatNumber(s.points, lang))}</td><td class="${cls}">${esc(verdict)}</td>
<td class="num">${s.offShare === null || s.offShare === undefined ? '' : esc(formatPercent(s.offShare, lang))}</td>
<td class="num">${s.meanDiff === null || s.meanDiff === undefined ? '' : esc(formatNumber(s.meanDiff, lang, 2))}</td>
<td>${images(s, ctx, title)}</td></tr>`;
}

function sceneTable(rows, t) {
  return `<table class="scenes"><tr><th>${esc(t.scene)}</th><th>${esc(t.points)}</th><th>${esc(t.result)}</th><th>${esc(t.pixelsOff)}</th><th>${esc(t.meanDiff)}</th><th>${esc(t.images)}</th></tr>${rows.join('\n')}</table>`;
}

function diagnosisBox(d, ctx) {
  if (!d) return '';
  const { t, lang } = ctx;
  const scenes = d.failing.join(', ');
  if (!d.matches.length) return `<div class="diagnosis">${esc(t.noMatch(scenes))}</div>`;
  const advice = [...new Map(d.matches.flat().map((m) => [m.id, m.what[lang]])).values()];
  return `<div class="diagnosis">${esc(t.matches(mistakeNames({ matches: d.matches }, lang), scenes))}${advice.map((a) => `<div class="note">${esc(a)}</div>`).join('')}</div>`;
}

function pageSection(page, r, g, ctx) {
  const { t, lang } = ctx;
  const d = readDiagnosis(r);
  const failing = r.scenes.filter((s) => !s.pass);
  const passing = r.scenes.filter((s) => s.pass);
  const pre = (list) => list.map((e) => `<pre>${esc(e)}</pre>`).join('');
  // A GLSL ES 1.00 habit that explains an error is said under it, in the report's language.
  const hinted = r.compileErrors.map((e, i) => withHint(e, r.shaderErrors?.[i], lang));
  const errors = r.compileErrors.length ? `<p class="fail">${esc(t.compileErrors)}</p>${pre(hinted)}` : '';
  const lint = r.lintWarnings?.length
    ? `<details><summary>${esc(t.shaderWarnings)} (${r.lintWarnings.length})</summary>${pre(r.lintWarnings)}</details>`
    : '';
  const other = r.otherErrors.map((e) => `<div class="warn">${esc(e)}</div>`).join('');
  const problem = r.problem ? `<div class="rejected">${esc(r.problem)}</div>` : '';
  const rows = failing.map((s) => sceneRow(page, s, d, g, ctx));
  const shown = failing.length ? sceneTable(rows, t) : '';
  // The passing scenes on demand, a button each (the page stays light for a class of a hundred).
  const buttons = passing.map((s) => images(s, ctx, `${ctx.groupLabel(g)} · ${lessonKey(page)} · ${s.name}`, s.name));
  const more = passing.length
    ? `<details class="passing"><summary>${esc(failing.length ? t.passing(passing.length) : t.allPass(passing.length))}</summary><p>${buttons.join(' · ')}</p></details>`
    : '';
  const cls = r.score === 100 ? 'pass' : 'fail';
  return `<h3>${esc(lessonKey(page))}: <span class="${cls}">${esc(formatNumber(r.score, lang))} / 100</span></h3>${problem}${errors}${other}${diagnosisBox(d, ctx)}${shown}${more}${lint}`;
}

function readmeBlock(readme, t) {
  if (!readme) return `<div class="warn">${esc(t.noReadme)}</div>`;
  const { authors, decisions, sources } = readme.fields;
  const list = authors.length
    ? `<table><tr><th>${esc(t.author)}</th><th>${esc(t.hours)}</th></tr>${authors.map((a) => `<tr><td>${esc(a.name)}</td><td class="num">${esc(Number.isNaN(a.hours) ? '?' : a.hours)}</td></tr>`).join('')}</table>`
    : `<div class="warn">${esc(t.badReadme(readme.name))}</div><pre class="text">${esc(readme.text.slice(0, 4000))}</pre>`;
  return `<details class="readme"><summary>${esc(t.readme)}</summary>${list}<p><b>${esc(t.decisions)}</b></p><pre class="text">${esc(decisions || '—')}</pre><p><b>${esc(t.sources)}</b></p><pre class="text">${esc(sources || '—')}</pre></details>`;
}

/** The hand-ins section. */
export function handinsSection(ctx) {
  const { graded, lessons, t, lang } = ctx;
  const sections = graded.map((g) => {
    const head = `<h2 id="${g.id}">${esc(ctx.groupLabel(g))} <span class="file">${esc(relativePath(ctx.out, g.file))}</span>: ${esc(formatNumber(g.total, lang))} / 100</h2>`;
    if (g.rejected) return `<article>${head}<div class="rejected">${esc(t.notGraded(g.rejected))}</div></article>`;
    const warnings = g.warnings.map((w) => `<div class="warn">${esc(w)}</div>`).join('');
    return `<article>${head}${readmeBlock(g.readme, t)}${elsewhereBox(ctx.outside, g)}${warnings}${lessons.map((p) => pageSection(p, g.pages[p], g, ctx)).join('')}</article>`;
  });
  return `<section id="handins"><h2 class="part">${esc(t.handins)}</h2>${sections.join('\n')}</section>`;
}
