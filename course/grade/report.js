// report.html: one page for the instructor (and, section by section, for each group): the
// grades table, then per hand-in the readme's authors and hours, the warnings, the shader
// compile errors at their HTML lines, the known mistake a failing page matches
// (course/grade/diagnosis.js), and per scene the reference, the student's render and the
// difference side by side; with --against, the matches with pages from elsewhere. Everything
// from a hand-in is escaped: it is hostile input.
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { PIXEL_THRESHOLD, MAX_OFF_SHARE, MAX_MEAN_DIFF } from '../../lesson/metric.js';
import { matchText } from './reason.js';
import { withHint } from '../../js/glsl-habits.js';
import { CITATION_TEXT, outsideAnchor } from '../similarity/citation.js';

/** Text made safe for HTML: every page built from a hand-in (this one, feedback, similarity) escapes with it. */
export const escapeHtml = (value) =>
  String(value ?? '').replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
const esc = escapeHtml;

const CSS = `
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5rem; color: #222; background: #fafafa; }
h1 { font-size: 1.4rem; } h2 { font-size: 1.15rem; margin-top: 2.5rem; border-top: 2px solid #888; padding-top: .8rem; }
h3 { font-size: 1rem; margin: 1.2rem 0 .4rem; }
table { border-collapse: collapse; margin: .4rem 0; background: #fff; }
th, td { border: 1px solid #ccc; padding: .25rem .5rem; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #176a2c; font-weight: 600; } .fail { color: #a1161b; font-weight: 600; }
.trouble { color: #8a5a00; font-weight: 600; background: #fff6d5; }
.warn { background: #fff6d5; border-left: 4px solid #d6a300; padding: .3rem .6rem; margin: .2rem 0; }
.rejected { background: #fde2e2; border-left: 4px solid #a1161b; padding: .3rem .6rem; }
pre { background: #272822; color: #f8f8f2; padding: .6rem; overflow-x: auto; font-size: 12px; }
pre.text { background: #fff; color: #222; border: 1px solid #ddd; white-space: pre-wrap; font: 13px/1.4 system-ui, sans-serif; }
.images { display: flex; gap: .4rem; } .images figure { margin: 0; text-align: center; font-size: 11px; color: #555; }
.images img { width: 160px; height: 160px; image-rendering: pixelated; border: 1px solid #bbb; background: #707080; }
.missing { width: 160px; height: 160px; display: flex; align-items: center; justify-content: center; border: 1px dashed #bbb; color: #999; }
.note { color: #666; font-size: 12px; }
.diagnosis { background: #eef3ff; border-left: 4px solid #3a5bd9; padding: .3rem .6rem; margin: .3rem 0; }
.elsewhere { background: #f6efff; border-left: 4px solid #7a3fc4; padding: .3rem .6rem; margin: .3rem 0; }
.cite-none { color: #a1161b; font-weight: 600; } .cite-other { color: #8a5a00; } .cite-cited { color: #176a2c; }
td.cite-none, td.cite-other, td.cite-cited { white-space: nowrap; }
`;

function image(file, out, caption) {
  if (!file) return `<figure><div class="missing">—</div><figcaption>${esc(caption)}</figcaption></figure>`;
  const src = path.relative(out, file).split(path.sep).map(encodeURIComponent).join('/');
  return `<figure><img src="${src}" alt="${esc(caption)}" loading="lazy"><figcaption>${esc(caption)}</figcaption></figure>`;
}

const pct = (x) => (x === null || x === undefined ? '' : `${(100 * x).toFixed(2)}%`);
const num = (x) => (x === null || x === undefined ? '' : x.toFixed(2));

// The known mistake a failing page matches, with what the student is told to check.
function diagnosisBox(d) {
  if (!d) return '';
  if (!d.matches.length) return `<div class="diagnosis">No known mistake matches (failing: ${esc(d.scenes.join(', '))}).</div>`;
  const what = [...new Map(d.matches.flat().map((m) => [m.id, m.what.en])).values()]
    .map((w) => `<div class="note">${esc(w)}</div>`)
    .join('');
  return `<div class="diagnosis">Matches ${esc(matchText(d))} on ${esc(d.scenes.join(', '))}.${what}</div>`;
}

function pageSection(page, r, out) {
  const rows = r.scenes
    .map(
      (s) => `<tr><td>${esc(s.name)}<div class="note">${esc(s.note)}</div></td><td class="num">${s.points}</td>
<td class="${s.pass ? 'pass' : s.trouble ? 'trouble' : 'fail'}">${esc(s.pass ? 'pass' : s.result || 'fail')}</td>
<td class="num">${pct(s.offShare)}</td><td class="num">${num(s.meanDiff)}</td>
<td><div class="images">${image(s.images.reference, out, 'reference')}${image(s.images.student, out, 'student')}${image(s.images.diff, out, 'difference')}</div></td></tr>`,
    )
    .join('\n');
  const errors = r.compileErrors.length
    ? `<p class="fail">Shader compile errors:</p>${r.compileErrors.map((e, i) => `<pre>${esc(withHint(e, r.shaderErrors?.[i], 'en'))}</pre>`).join('')}`
    : '';
  const other = r.otherErrors.length ? r.otherErrors.map((e) => `<div class="warn">${esc(e)}</div>`).join('') : '';
  const problem = r.problem ? `<div class="rejected">${esc(r.problem)}</div>` : '';
  const lint = (r.lintWarnings ?? []).length ? `<p>Shader warnings:</p>${r.lintWarnings.map((w) => `<pre>${esc(w)}</pre>`).join('')}` : '';
  return `<h3>${esc(page)}: ${r.score} / 100</h3>${problem}${errors}${lint}${other}${diagnosisBox(r.diagnosis)}
<table><tr><th>scene</th><th>points</th><th>result</th><th>pixels off</th><th>mean diff</th><th>reference · student · difference</th></tr>
${rows}</table>`;
}

function readmeSection(readme) {
  if (!readme) return '<div class="warn">No readme in the hand-in.</div>';
  const { authors, decisions, sources } = readme.fields;
  const list = authors.length
    ? `<table><tr><th>author</th><th>hours</th></tr>${authors.map((a) => `<tr><td>${esc(a.name)}</td><td class="num">${esc(Number.isNaN(a.hours) ? '?' : a.hours)}</td></tr>`).join('')}</table>`
    : `<div class="warn">The readme (${esc(readme.name)}) lists no authors in the expected form; its text:</div><pre class="text">${esc(readme.text.slice(0, 4000))}</pre>`;
  return `${list}<p><b>Design decisions:</b></p><pre class="text">${esc(decisions || '—')}</pre><p><b>Sources:</b></p><pre class="text">${esc(sources || '—')}</pre>`;
}

/**
 * The matches with pages from elsewhere (matchOutside()'s result, or
 * null without --against): a table in its order (no source named in the readme first), each row
 * linking to the hand-in's section and to the statements side by side on similarity.html. Only
 * for the instructor: no grade, reason or feedback is made from it. '' when there is none.
 */
export function outsideSection(outside) {
  if (!outside) return '';
  const alike = (m) => (m.identical ? 'same text' : `${(100 * m.score).toFixed(0)}%`);
  const rows = outside.matches.map(
    (m, i) =>
      `<tr><td><a href="#${esc(m.handin.id)}">${esc(m.handin.file ?? m.handin.label)}</a></td><td>${esc(m.page)}</td>` +
      `<td><a href="similarity.html#${outsideAnchor(i)}">${esc(m.outside.file)}</a></td><td>${esc(m.outside.label)}</td>` +
      `<td class="num">${alike(m)}</td><td class="cite-${m.citation}">${esc(CITATION_TEXT[m.citation])}</td></tr>`,
  );
  const body = rows.length
    ? `<table><tr><th>hand-in</th><th>page</th><th>page from elsewhere</th><th>from</th><th>alike</th><th>readme</th></tr>\n${rows.join('\n')}</table>`
    : `<p>No hand-in page is ${(100 * outside.options.minScore).toFixed(0)}% alike or more to any of them.</p>`;
  return `<h2 id="elsewhere">Code from elsewhere</h2><div class="elsewhere">Compared with ${outside.compared.pages} pages from elsewhere
(earlier years, repositories, pages collected), as on similarity.html; for the instructor to judge: no grade, reason or
feedback depends on it.</div>${body}`;
}

// One hand-in's matches with pages from elsewhere, in its section of the report.
function elsewhereBox(outside, g) {
  const mine = (outside?.matches ?? []).map((m, i) => ({ m, i })).filter(({ m }) => m.handin.id === g.id);
  if (!mine.length) return '';
  const items = mine.map(
    ({ m, i }) =>
      `<div>${esc(m.page)}: ${m.identical ? 'the same text as' : `${(100 * m.score).toFixed(0)}% alike to`} <a href="similarity.html#${outsideAnchor(i)}">${esc(m.outside.file)}</a> (${esc(m.outside.label)}); <span class="cite-${m.citation}">${esc(CITATION_TEXT[m.citation])}</span>.</div>`,
  );
  return `<div class="elsewhere"><b>Code from elsewhere</b> (not graded):${items.join('')}</div>`;
}

/**
 * The whole report. `graded`: grade()'s per hand-in results; `out`: the folder it lives in;
 * `outside`: the matches with pages from elsewhere (outsideSection()), or null.
 */
export function reportHtml({ graded, scenes, out, lessons, restarts = 0, outside = null }) {
  const keys = lessons.map(lessonKey);
  const summary = graded
    .map(
      (
        g,
      ) => `<tr><td><a href="#${g.id}">${esc(g.file)}</a></td><td class="num">${esc(g.group ?? '')}</td><td class="num"><b>${g.total}</b></td>
${lessons.map((p) => `<td class="num">${g.pages[p]?.score ?? 0}</td>`).join('')}<td>${esc(g.reason)}</td></tr>`,
    )
    .join('\n');
  const sections = graded
    .map((g) => {
      const head = `<h2 id="${g.id}">Group ${esc(g.group ?? '?')} — ${esc(path.basename(g.file))}: ${g.total} / 100</h2>`;
      if (g.rejected) return `${head}<div class="rejected">Not graded: ${esc(g.rejected)}</div>`;
      const warnings = g.warnings.map((w) => `<div class="warn">${esc(w)}</div>`).join('');
      return `${head}${readmeSection(g.readme)}${elsewhereBox(outside, g)}${warnings}${lessons.map((p) => pageSection(p, g.pages[p], out)).join('')}`;
    })
    .join('\n');
  const count = Object.values(scenes.pages).reduce((n, list) => n + list.length, 0);
  return `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Práctica 03 — grading report</title><style>${CSS}</style></head>
<body>
<h1>Práctica 03 — grading report</h1>
<p class="note">${graded.length} hand-ins, ${count} scenes at ${esc(scenes.size)}. A scene passes when at most ${(100 * MAX_OFF_SHARE).toFixed(1)}%
of its pixels differ from the reference by more than ${PIXEL_THRESHOLD}/255 (after forgiving one-pixel shifts) and the mean difference is at
most ${MAX_MEAN_DIFF}/255; a page scores the share of its points passed. A scene marked "check this hand-in by hand" timed out or
crashed twice, the second time on a fresh browser with three times the time limit.${restarts ? ` Browsers were restarted ${restarts} time(s).` : ''}</p>
<table><tr><th>file</th><th>group</th><th>total</th>${keys.map((k) => `<th>${esc(k)}</th>`).join('')}<th>reason</th></tr>
${summary}</table>
${outsideSection(outside)}
${sections}
</body></html>
`;
}
