// The part of the grading folder's similarity.html for matches with pages from elsewhere
// (matchOutside): a table, those whose readme names no source first, then each
// match with the hand-in's statements and the outside page's side by side, as each was written.
// For the instructor, in English like the rest of the page; it changes no grade and says so.
import { escapeHtml as esc } from '../grade/report.js';
import { pairSection } from './report.js';
import { CITATION_TEXT, outsideAnchor } from './citation.js';

const alike = (m) => (m.identical ? 'same text' : `${(100 * m.score).toFixed(0)}%`);
const origin = (m) =>
  esc(m.outside.label) +
  (m.outside.source && m.outside.source !== m.outside.label ? ` <span class="note">${esc(m.outside.source)}</span>` : '');

/**
 * The section from matchOutside()'s result; `labelOf(handin)` names a hand-in as the rest of the
 * page does.
 */
export function outsideHtml({ matches, compared, excluded, options }, labelOf = (h) => h.label) {
  const rows = matches.map(
    (m, i) =>
      `<tr><td class="num"><a href="#${outsideAnchor(i)}">${i + 1}</a></td><td>${esc(labelOf(m.handin))}</td><td>${esc(m.page)}</td>` +
      `<td>${esc(m.outside.file)}</td><td>${origin(m)}</td><td class="num"><span class="bar" style="width:${Math.round(80 * m.score)}px"></span>${alike(m)}</td>` +
      `<td class="cite-${m.citation}">${esc(CITATION_TEXT[m.citation])}${m.citedAs ? ` (${esc(m.citedAs)})` : ''}</td></tr>`,
  );
  const table = matches.length
    ? `<table><tr><th>#</th><th>hand-in</th><th>page</th><th>page from elsewhere</th><th>from</th><th>alike</th><th>readme</th></tr>\n${rows.join('\n')}</table>`
    : `<p>No hand-in page is ${(100 * options.minScore).toFixed(0)}% alike or more to a page from elsewhere.</p>`;
  const skipped = compared.skipped.length
    ? ` ${compared.skipped.length} file(s) could not be read: ${compared.skipped
        .slice(0, 5)
        .map((s) => `${esc(s.file)} (${esc(s.why)})`)
        .join('; ')}${compared.skipped.length > 5 ? '; …' : ''}.`
    : '';
  const sections = matches.map((m, i) =>
    pairSection(
      {
        a: { label: labelOf(m.handin), sources: m.handin.sources },
        b: { label: m.outside.file, sources: m.outside.sources },
        shared: m.shared,
      },
      i,
      {
        anchor: outsideAnchor(i),
        title: `${esc(labelOf(m.handin))} ↔ ${esc(m.outside.file)}: ${m.identical ? 'the same shader text' : `${alike(m)} alike`}`,
        note: `<p>From ${origin(m)}; <span class="cite-${m.citation}">${esc(CITATION_TEXT[m.citation])}</span>${m.citedAs ? ` (as <code>${esc(m.citedAs)}</code>)` : ''}.</p>`,
      },
    ),
  );
  return `<h2 class="part" id="outside">Code from elsewhere</h2>
<p class="note">Each hand-in's lesson pages compared with ${compared.pages} pages from elsewhere (earlier years, repositories,
pages collected) as with a classmate's: the kit skeleton's statements and those more than ${(100 * options.commonShare).toFixed(0)}%
of the class, or of the outside pages of that lesson, contain are not counted (${excluded.common} statements); pages from
${(100 * options.minScore).toFixed(0)}% and pages of the same text are listed, at most ${options.perPage} per hand-in page, those whose readme
names no source first and those whose readme cites the page last. The handout forbids third-party code and asks that
every source consulted be named in the readme; whether a match is copying is for the instructor to judge.${skipped}</p>
${table}
${sections.join('\n')}`;
}

/** One line for a CLI: how many matches, and how many of them no readme explains. */
export function outsideSummary({ matches, compared }) {
  const unnamed = matches.filter((m) => m.citation === 'none').length;
  return `code from elsewhere: ${matches.length} match(es) with ${compared.pages} pages from elsewhere, ${unnamed} where the readme names no source (similarity.html, report.html)${compared.skipped.length ? `; ${compared.skipped.length} outside file(s) unreadable` : ''}`;
}
