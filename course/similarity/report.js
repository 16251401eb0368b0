// The grading folder's similarity.html: the pairs of hand-ins compareHandins found nearly the
// same, best first, each with its shared statements side by side, as each student wrote them,
// at the lines of their own files.
// For the instructor, in English like report.html; it changes no grade and says so.
import { escapeHtml as esc } from '../grade/report.js';

const CSS = `
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5rem; color: #222; background: #fafafa; }
h1 { font-size: 1.4rem; } h2 { font-size: 1.1rem; margin: 2rem 0 .4rem; border-top: 2px solid #888; padding-top: .7rem; }
.banner { background: #e8f0fe; border-left: 4px solid #1a56c4; padding: .5rem .8rem; margin: .6rem 0 1rem; }
table { border-collapse: collapse; background: #fff; margin: .4rem 0; }
table.code { width: 100%; table-layout: fixed; }
.code col.ln { width: 4.5em; }
th, td { border: 1px solid #ccc; padding: .25rem .5rem; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.bar { display: inline-block; height: .7em; background: #c0392b; vertical-align: middle; margin-right: .4em; }
.code td { font: 12px/1.35 ui-monospace, Menlo, Consolas, monospace; white-space: pre-wrap; overflow-wrap: anywhere; }
.code td.ln { color: #888; text-align: right; user-select: none; }
.code th { font-weight: 600; }
.page { font-weight: 600; background: #f0f0f3; }
.note { color: #666; font-size: 12px; }
ul.rare { margin: .2rem 0 .6rem; } ul.rare code { background: #fff3cd; }
h2.part { font-size: 1.25rem; border-top: 4px solid #444; }
.cite-none { color: #a1161b; font-weight: 600; } .cite-other { color: #8a5a00; } .cite-cited { color: #176a2c; }
td.cite-none, td.cite-other, td.cite-cited { white-space: nowrap; }
`;

const MAX_ROWS = 60; // shared statements shown per pair

// The statement as the student wrote it (its own text, not the whole line: a line may hold two).
const written = (text, unit) =>
  String(text)
    .slice(unit.start, unit.end)
    .replace(/\n[ \t]*/g, '\n  ');
const lineLabel = (unit) => (unit.last > unit.first ? `${unit.first}-${unit.last}` : String(unit.first));

function sourceOf(handin, page, id) {
  const shader = handin.sources[page]?.[id];
  return { text: typeof shader === 'string' ? shader : (shader?.text ?? '') };
}

const alike = (pair) => (pair.identical ? 'the same shader text' : `${(100 * pair.score).toFixed(0)}% alike`);
const KIND_LABELS = { comment: 'comment', name: 'name', number: 'number written' };
const MAX_RARE = 20;

// What the two share that most of the class does not, rarest first.
function rareList(pair) {
  const rare = pair.rare ?? [];
  if (!rare.length) return pair.identical ? '<p class="note">They share nothing the rest of the class does not write too.</p>' : '';
  const items = rare
    .slice(0, MAX_RARE)
    .map(
      (r) =>
        `<li>${KIND_LABELS[r.kind]} <code>${esc(r.text)}</code> <span class="note">(${r.holders === 2 ? 'only these two' : `${r.holders} hand-ins`})</span></li>`,
    );
  const more = rare.length > MAX_RARE ? `<li class="note">and ${rare.length - MAX_RARE} more</li>` : '';
  return `<p>Shared and rare in the class:</p><ul class="rare">${items.join('')}${more}</ul>`;
}

/**
 * One pair's section: its heading (`title`, default "a ↔ b: how alike") at `anchor`, `note`
 * (default: what the two share that the class does not) and their shared statements side by side.
 */
export function pairSection(pair, index, { anchor = `pair${index + 1}`, title = null, note = rareList(pair) } = {}) {
  const rows = [];
  let last = '';
  for (const s of pair.shared.slice(0, MAX_ROWS)) {
    const where = `${s.page} · ${s.id}`;
    if (where !== last) rows.push(`<tr><td colspan="4" class="page">${esc(where)}</td></tr>`);
    last = where;
    const left = sourceOf(pair.a, s.page, s.id);
    const right = sourceOf(pair.b, s.page, s.id);
    rows.push(
      `<tr><td class="ln">${lineLabel(s.left)}</td><td>${esc(written(left.text, s.left))}</td>` +
        `<td class="ln">${lineLabel(s.right)}</td><td>${esc(written(right.text, s.right))}</td></tr>`,
    );
  }
  const more =
    pair.shared.length > MAX_ROWS ? `<p class="note">${pair.shared.length - MAX_ROWS} more shared statements not shown.</p>` : '';
  return `<h2 id="${esc(anchor)}">${index + 1}. ${title ?? `${esc(pair.a.label)} ↔ ${esc(pair.b.label)}: ${alike(pair)}`}</h2>
${note}
<table class="code"><colgroup><col class="ln"><col><col class="ln"><col></colgroup>
<tr><th>line</th><th>${esc(pair.a.label)}</th><th>line</th><th>${esc(pair.b.label)}</th></tr>
${rows.join('\n')}</table>${more}`;
}

/**
 * The whole page from compareHandins()'s result; `count` is the number of hand-ins compared;
 * `outside`, the section of matches with pages from elsewhere (outsideHtml), or ''.
 */
export function similarityHtml({ pairs, excluded, options }, count, outside = '') {
  const summary = pairs.length
    ? `<table><tr><th>#</th><th>hand-in</th><th>hand-in</th><th>alike</th></tr>${pairs
        .map(
          (p, i) =>
            `<tr><td class="num"><a href="#pair${i + 1}">${i + 1}</a></td><td>${esc(p.a.label)}</td><td>${esc(p.b.label)}</td><td class="num"><span class="bar" style="width:${Math.round(80 * p.score)}px"></span>${p.identical ? 'same text' : `${(100 * p.score).toFixed(0)}%`}</td></tr>`,
        )
        .join('\n')}</table>`
    : `<p>No pair of hand-ins is ${(100 * options.minScore).toFixed(0)}% alike or more.</p>`;
  return `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Práctica 03 — similar hand-ins</title><style>${CSS}</style></head>
<body>
<h1>Práctica 03 — similar hand-ins</h1>
<div class="banner"><b>For a human to look at. This page changes no grade</b>: a high score means two hand-ins share
most of their shader statements once comments, spacing, names and number spelling are set aside; whether that is
copying is for the instructor to judge (a short correct answer can only be written a few ways).</div>
${outside && `${outside}\n<h2 class="part">Hand-ins of this class alike</h2>`}
<p class="note">${count} hand-ins compared. Not counted: the ${excluded.kit} statements of the kit skeleton every hand-in
starts from, and ${excluded.common} statements that more than ${(100 * options.commonShare).toFixed(0)}% of the hand-ins contain.
A pair's score weighs each shared statement (and each shared pair of consecutive statements) by its length; pairs
from ${(100 * options.minScore).toFixed(0)}% are listed. Two hand-ins whose shaders are the same text once spacing and comments
are set aside are always listed, first, whatever the class shares (a short lesson's correct answers are alike), each with
what the two share that at most ${(100 * options.commonShare).toFixed(0)}% of the hand-ins hold (comments, names, numbers as
written), rarest first; those with the rarest go first.</p>
${summary}
${pairs.map((pair, i) => pairSection(pair, i)).join('\n')}
</body></html>
`;
}
