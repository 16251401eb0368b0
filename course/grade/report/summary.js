// The class at a glance, the report's first screen: the totals as a histogram, the share of the
// graded hand-ins that pass each page and each scene, and each known mistake with the groups
// whose pages look like it.
import { lessonKey } from '../../../lesson/pages.js';
import { namedMistakes, readDiagnosis } from '../diagnosis-read.js';
import { formatNumber, formatPercent } from '../../feedback/i18n.js';
import { escapeHtml as esc } from './html.js';

const BINS = ['0', '10', '20', '30', '40', '50', '60', '70', '80', '90', '100'];

/** How many totals fall in [0, 10), …, [90, 100) and on 100. */
export function histogram(totals) {
  const counts = BINS.map(() => 0);
  for (const t of totals) counts[t >= 100 ? 10 : Math.max(0, Math.floor(t / 10))]++;
  return counts;
}

function histogramSvg(counts, t) {
  const [w, h, top, bottom] = [26, 110, 14, 18];
  const max = Math.max(1, ...counts);
  const bars = counts
    .map((n, i) => {
      const height = Math.round((h * n) / max);
      const x = i * (w + 4);
      return `<g><rect x="${x}" y="${top + h - height}" width="${w}" height="${height}" fill="${i === 10 ? '#2e8540' : '#5b6fd6'}"/>
<text x="${x + w / 2}" y="${top + h - height - 3}" text-anchor="middle">${n || ''}</text>
<text x="${x + w / 2}" y="${top + h + 13}" text-anchor="middle">${BINS[i]}</text></g>`;
    })
    .join('');
  const width = counts.length * (w + 4);
  return `<svg class="histogram" viewBox="0 0 ${width} ${top + h + bottom}" width="${width}" height="${top + h + bottom}" role="img" aria-label="${esc(`${t.histogram}: ${counts.join(', ')} ${t.handinsAxis}`)}">${bars}</svg>`;
}

const rateClass = (share) => (share >= 0.9 ? 'r-good' : share >= 0.6 ? 'r-mid' : 'r-bad');
const rateCell = (label, share, lang) =>
  `<span class="rate ${rateClass(share)}" title="${esc(label)}"><b>${esc(label)}</b> ${esc(formatPercent(share, lang))}</span>`;

function passRates(ctx) {
  const { graded, lessons, scenes, lang, t } = ctx;
  const marked = graded.filter((g) => !g.rejected);
  const rows = lessons.map((page) => {
    const list = scenes.pages[lessonKey(page)] ?? [];
    const share = (pass) => (marked.length ? marked.filter(pass).length / marked.length : 0);
    const pageShare = share((g) => g.pages[page]?.score === 100);
    const cells = list.map((s) =>
      rateCell(
        s.name,
        share((g) => g.pages[page]?.scenes.find((x) => x.name === s.name)?.pass),
        lang,
      ),
    );
    return `<tr><th>${rateCell(lessonKey(page), pageShare, lang)}</th><td>${cells.join(' ')}</td></tr>`;
  });
  return `<table class="rates">${rows.join('')}</table><p class="note">${esc(t.passRateNote)} (${marked.length})</p>`;
}

/** Every mistake named in the class: [{ mistake, page, groups: [graded] }], most groups first. */
export function mistakeCounts(graded, lessons) {
  const found = new Map();
  for (const g of graded) {
    for (const page of lessons) {
      for (const m of namedMistakes(g.pages[page])) {
        const entry = found.get(m.id) ?? { mistake: m, page, groups: [] };
        if (!entry.groups.includes(g)) entry.groups.push(g);
        found.set(m.id, entry);
      }
    }
  }
  return [...found.values()].sort((a, b) => b.groups.length - a.groups.length || a.mistake.id.localeCompare(b.mistake.id));
}

function mistakesList(ctx) {
  const { graded, lessons, lang, t } = ctx;
  const counts = mistakeCounts(graded, lessons);
  const unknown = graded.reduce((n, g) => n + lessons.filter((p) => readDiagnosis(g.pages[p])?.matches.length === 0).length, 0);
  const rows = counts.map(
    ({ mistake, page, groups }) =>
      `<tr><td>${esc(mistake.name[lang])}<div class="note">${esc(lessonKey(page))}</div></td><td class="num">${esc(t.groupsMade(groups.length))}</td>
<td>${groups.map((g) => `<a href="#${g.id}">${esc(ctx.groupLabel(g))}</a>`).join(' ')}</td></tr>`,
  );
  const list = rows.length ? `<table class="mistakes">${rows.join('')}</table>` : `<p>${esc(t.noMistakes)}</p>`;
  return `${list}${unknown ? `<p class="note">${esc(t.unknown(formatNumber(unknown, lang)))}</p>` : ''}`;
}

/** The summary section. */
export function summarySection(ctx) {
  const { graded, t } = ctx;
  const totals = graded.map((g) => g.total);
  return `<section id="summary" class="summary"><h2>${esc(t.summary)}</h2><div class="grid">
<div><h3>${esc(t.histogram)}</h3>${histogramSvg(histogram(totals), t)}</div>
<div><h3>${esc(t.passRate)}</h3>${passRates(ctx)}</div>
<div class="mistakes-box"><h3>${esc(t.mistakes)}</h3>${mistakesList(ctx)}</div>
</div></section>`;
}
