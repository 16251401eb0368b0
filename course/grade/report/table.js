// The one table of the class: group, total, each page's score, the mistakes named and the
// similarity flags, one row per hand-in. The report's inline script
// sorts it by any column (a button in each header: mouse or keyboard) and filters it by text;
// each cell carries its sort key, so sorting never reads the words shown.
import { lessonKey } from '../../../lesson/pages.js';
import { namedMistakes } from '../diagnosis-read.js';
import { formatNumber, formatPercent } from '../../feedback/i18n.js';
import { escapeHtml as esc } from './html.js';

const scoreClass = (s) => (s === 100 ? 's-full' : s >= 50 ? 's-mid' : 's-low');

function header(label, key, type, t) {
  return `<th scope="col" aria-sort="none"><button type="button" data-key="${key}" data-type="${type}" title="${esc(t.sortBy(label))}">${esc(label)}<span class="arrow" aria-hidden="true"></span></button></th>`;
}

function row(g, ctx) {
  const { lessons, lang, t } = ctx;
  const mistakes = lessons.flatMap((p) => namedMistakes(g.pages[p]).map((m) => m.name[lang]));
  const similar = ctx.flags.get(g.id) ?? [];
  const cells = [
    `<td data-v="${g.group ?? -1}"><a href="#${g.id}">${esc(ctx.groupLabel(g))}</a></td>`,
    `<td class="num" data-v="${g.total}"><b>${esc(formatNumber(g.total, lang))}</b></td>`,
    ...lessons.map((p) => {
      const s = g.pages[p]?.score ?? 0;
      return `<td class="num ${g.rejected ? '' : scoreClass(s)}" data-v="${s}">${esc(formatNumber(s, lang))}</td>`;
    }),
    `<td data-v="${esc(mistakes.join(' '))}">${g.rejected ? `<span class="fail">${esc(t.notGraded(g.rejected))}</span>` : esc(mistakes.join(' · '))}</td>`,
    `<td data-v="${similar.length ? 1 - similar[0].score : 2}">${similar
      .map((s) => `<a href="#${s.id}">${esc(t.similarTo(s.label, formatPercent(s.score, lang)))}</a>`)
      .join('<br>')}</td>`,
  ];
  return `<tr>${cells.join('')}</tr>`;
}

/** The table section. */
export function tableSection(ctx) {
  const { graded, lessons, t } = ctx;
  const heads = [
    header(t.group, 'group', 'num', t),
    header(t.total, 'total', 'num', t),
    ...lessons.map((p) => header(lessonKey(p), lessonKey(p), 'num', t)),
    header(t.named, 'mistakes', 'text', t),
    header(t.similar, 'similar', 'num', t),
  ];
  return `<section id="grades"><h2>${esc(t.table)}</h2>
<p class="controls"><label>${esc(t.filter)} <input type="search" id="filter" placeholder="${esc(t.filterHint)}" autocomplete="off"></label>
<span id="shown" role="status" aria-live="polite" data-template="${esc(t.shown('{n}', '{of}'))}">${esc(t.shown(graded.length, graded.length))}</span></p>
<div class="table-box"><table id="class-table"><thead><tr>${heads.join('')}</tr></thead>
<tbody>${graded.map((g) => row(g, ctx)).join('\n')}</tbody></table></div></section>`;
}
