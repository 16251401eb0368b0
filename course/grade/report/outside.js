// The report's part of the comparison with pages from elsewhere (`--against`, the similarity
// room's outsideMatches()): a section listing the matches, and a box in each hand-in's section.
// Only for the instructor: no grade, reason or feedback is made from it.
import { CITATION_TEXT, outsideAnchor } from '../../similarity/citation.js';
import { escapeHtml as esc } from './html.js';

export const OUTSIDE_CSS = `
.elsewhere { background: #f6efff; border-left: 4px solid #7a3fc4; padding: .3rem .6rem; margin: .3rem 0; }
.cite-none { color: #a1161b; font-weight: 600; } .cite-other { color: #8a5a00; } .cite-cited { color: #176a2c; }
td.cite-none, td.cite-other, td.cite-cited { white-space: nowrap; }
`;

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
export function elsewhereBox(outside, g) {
  const mine = (outside?.matches ?? []).map((m, i) => ({ m, i })).filter(({ m }) => m.handin.id === g.id);
  if (!mine.length) return '';
  const items = mine.map(
    ({ m, i }) =>
      `<div>${esc(m.page)}: ${m.identical ? 'the same text as' : `${(100 * m.score).toFixed(0)}% alike to`} <a href="similarity.html#${outsideAnchor(i)}">${esc(m.outside.file)}</a> (${esc(m.outside.label)}); <span class="cite-${m.citation}">${esc(CITATION_TEXT[m.citation])}</span>.</div>`,
  );
  return `<div class="elsewhere"><b>Code from elsewhere</b> (not graded):${items.join('')}</div>`;
}
