// report.html: the instructor's dashboard of a grading, one self-contained file (inline style
// and a few lines of inline script; the images are the grading folder's own, at relative paths)
// in the course's language. The page is a list of sections (REPORT_SECTIONS), each a function
// of the class's context returning its HTML: the summary of the class, the one table of grades,
// then each hand-in with its failing scenes; a tool adds a section by adding a function.
// Everything from a hand-in is escaped: it is hostile input.
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { lessonUrl, sceneParams } from '../../lesson/url.js';
import { PIXEL_THRESHOLD, MAX_OFF_SHARE, MAX_MEAN_DIFF } from '../../lesson/metric.js';
import { formatNumber, formatPercent } from '../feedback/i18n.js';
import { escapeHtml, relativeUrl } from './report/html.js';
import { reportStrings } from './report/strings.js';
import { summarySection } from './report/summary.js';
import { tableSection } from './report/table.js';
import { handinsSection } from './report/handin.js';
import { REPORT_CSS } from './report/style.js';
import { REPORT_SCRIPT } from './report/script.js';
import { outsideSection, OUTSIDE_CSS } from './report/outside.js';

export { escapeHtml, outsideSection };
const esc = escapeHtml;

/** The report's sections in order; each (ctx) => HTML ('' for none): with --against, the pages from elsewhere after the table. */
export const REPORT_SECTIONS = [summarySection, tableSection, (ctx) => outsideSection(ctx.outside), handinsSection];

/** Each hand-in's similar others, closest first: Map id -> [{ id, label, score }]. */
function flagsOf(similar, graded, groupLabel) {
  const byId = new Map(graded.map((g) => [g.id, g]));
  const flags = new Map();
  for (const { a, b, score } of similar) {
    if (!byId.has(a) || !byId.has(b)) continue;
    for (const [x, y] of [
      [a, b],
      [b, a],
    ])
      flags.set(x, [...(flags.get(x) ?? []), { id: y, label: groupLabel(byId.get(y)), score }]);
  }
  for (const list of flags.values()) list.sort((p, q) => q.score - p.score);
  return flags;
}

/**
 * What every section reads: { graded, scenes, lessons, lang, t (the strings), out, flags, outside,
 * groupLabel(g), sceneUrl(page, scene, inspect) (the lesson page with the scene, relative to
 * `out`, null without `root`) }.
 */
export function reportContext({ graded, scenes, out, lessons, lang = 'en', root = null, similar = [], outside = null }) {
  const t = reportStrings(lang);
  const groupLabel = (g) => (g.group === null || g.group === undefined ? path.basename(g.file) : t.groupTitle(g.group));
  const base = root ? relativeUrl(out, root) || '.' : null;
  const sceneUrl = (page, name, inspect) => {
    const scene = scenes.pages[lessonKey(page)]?.find((s) => s.name === name);
    return base && scene ? lessonUrl(base, page, sceneParams(scene, { size: scenes.size, lang, inspect })) : null;
  };
  return { graded, scenes, lessons, lang, t, out, outside, groupLabel, sceneUrl, flags: flagsOf(similar, graded, groupLabel) };
}

/**
 * The whole report. `graded`: grade()'s per hand-in results; `out`: the folder it lives in;
 * `lang`: 'es' or 'en'; `root`: the repository whose lesson pages the scene links open;
 * `similar`: [{ a, b, score }] pairs of hand-in ids flagged as alike; `outside`: the matches with
 * pages from elsewhere (outsideMatches()'s, or null); `sections`: REPORT_SECTIONS
 * or a list with more.
 */
export function reportHtml({ sections = REPORT_SECTIONS, ...options }) {
  const ctx = reportContext(options);
  const { t, lang, graded, scenes } = ctx;
  const count = Object.values(scenes.pages).reduce((n, list) => n + list.length, 0);
  const rule = t.rule(formatPercent(MAX_OFF_SHARE, lang), PIXEL_THRESHOLD, formatNumber(MAX_MEAN_DIFF, lang));
  return `<!DOCTYPE html>
<html lang="${lang}"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>${esc(t.title)}</title><style>${REPORT_CSS}${OUTSIDE_CSS}</style></head>
<body>
<header><h1>${esc(t.title)}</h1>
<p class="note">${esc(t.intro(graded.length, count, scenes.size))} ${esc(rule)} ${esc(t.links)}</p></header>
${sections.map((section) => section(ctx)).join('\n')}
<dialog id="zoom" data-captions="${esc(JSON.stringify([t.reference, t.student, t.difference]))}"><h2></h2><button type="button" class="close">${esc(t.close)}</button><div class="big"></div></dialog>
<script>${REPORT_SCRIPT}</script>
</body></html>
`;
}
