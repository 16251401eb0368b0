// Which lines of a page changed relative to the kit, outside the shaders (handout, section 2:
// only the shaders are to be edited). A longest-common-subsequence diff over lines: pages are a
// few hundred lines, so the O(n·m) table is small and the result is the familiar one.

import { outsideShaders } from './shader-tags.js';

const MAX_CELLS = 4_000_000; // ~2000 × 2000 lines; beyond that, report the whole page as changed

/**
 * Changes turning `before` into `after`: [{ kind: 'removed' | 'added', line, text }], where
 * `line` is the line number in `before` for removals and in `after` for additions.
 */
export function lineChanges(before, after) {
  const a = before.split('\n');
  const b = after.split('\n');
  if (a.length * b.length > MAX_CELLS) {
    return [...a.map((text, i) => ({ kind: 'removed', line: i + 1, text })), ...b.map((text, i) => ({ kind: 'added', line: i + 1, text }))];
  }
  // lcs[i][j]: length of the LCS of a[i..] and b[j..], filled from the end.
  const width = b.length + 1;
  const lcs = new Uint32Array((a.length + 1) * width);
  for (let i = a.length - 1; i >= 0; i--) {
    for (let j = b.length - 1; j >= 0; j--) {
      lcs[i * width + j] = a[i] === b[j] ? lcs[(i + 1) * width + j + 1] + 1 : Math.max(lcs[(i + 1) * width + j], lcs[i * width + j + 1]);
    }
  }
  const changes = [];
  let i = 0;
  let j = 0;
  while (i < a.length || j < b.length) {
    if (i < a.length && j < b.length && a[i] === b[j]) {
      i++;
      j++;
    } else if (j < b.length && (i === a.length || lcs[i * width + j + 1] >= lcs[(i + 1) * width + j])) {
      changes.push({ kind: 'added', line: j + 1, text: b[j] });
      j++;
    } else {
      changes.push({ kind: 'removed', line: i + 1, text: a[i] });
      i++;
    }
  }
  return changes;
}

/**
 * Changes outside the shader tags between the kit's page and a hand-in's, each part compared
 * with its counterpart so that a longer shader does not count as changed lines. Line numbers
 * are those of the hand-in's page for additions and of the kit's page for removals. Either
 * page may have its shaders blanked (the kit manifest stores it so).
 */
export function outsideChanges(kitHtml, html) {
  const kit = outsideShaders(kitHtml);
  const mine = outsideShaders(html);
  if (kit.length !== mine.length) {
    // A shader tag added or removed: the parts no longer pair up, so compare them whole.
    return lineChanges(kit.map((p) => p.text).join(''), mine.map((p) => p.text).join(''));
  }
  return kit.flatMap((part, i) =>
    lineChanges(part.text, mine[i].text).map((c) => ({
      ...c,
      line: c.line - 1 + (c.kind === 'added' ? mine[i].line : part.line),
    })),
  );
}

/** "lines 12, 40-42" for a list of line numbers (sorted, runs joined). */
export function lineRanges(lines) {
  const sorted = [...new Set(lines)].sort((x, y) => x - y);
  const runs = [];
  for (const n of sorted) {
    const last = runs[runs.length - 1];
    if (last && n === last[1] + 1) last[1] = n;
    else runs.push([n, n]);
  }
  const text = runs.map(([s, e]) => (s === e ? `${s}` : `${s}-${e}`)).join(', ');
  return `${sorted.length === 1 ? 'line' : 'lines'} ${text}`;
}

/** One-line summary: "lines 12, 40-42 of the hand-in differ from the kit", or '' if none. */
export function describeChanges(changes) {
  const added = changes.filter((c) => c.kind === 'added').map((c) => c.line);
  const removed = changes.filter((c) => c.kind === 'removed').map((c) => c.line);
  const parts = [];
  if (added.length) parts.push(`${lineRanges(added)} added or changed`);
  if (removed.length) parts.push(`${lineRanges(removed)} of the kit removed or changed`);
  return parts.join('; ');
}
