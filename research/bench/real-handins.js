// The diagnosis on real student code (../shared/real-handins, when present: never copied into
// the project): the hand-ins graded as an instructor would, and per page the verdict and the
// mistakes expected (its expected.json's tags, read through its mistake_patterns) against what
// the grade's reason names.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { grade, REPO_ROOT } from '../../course/grade/grade.js';

export const REAL_HANDINS = path.resolve(REPO_ROOT, '../shared/real-handins');

// The part of a reason about one page: from its name to the next page's.
function about(reason, page) {
  const at = reason.indexOf(page);
  if (at < 0) return '';
  const rest = reason.slice(at + page.length);
  const next = rest.search(/\b(phong|envMapping|normalMapping|simpleTexture)\.html/);
  return next < 0 ? rest : rest.slice(0, next);
}

/** null when `dir` is absent; else { rows: [{ handin, page, expected, got, verdictAgrees, tags, named, agree, reason }], seconds }. */
export async function benchRealHandins({ dir = REAL_HANDINS, jobs = 2 } = {}) {
  const file = path.join(dir, 'expected.json');
  if (!fs.existsSync(file)) return null;
  const expected = JSON.parse(fs.readFileSync(file, 'utf8'));
  const patterns = expected.mistake_patterns ?? {};
  const inputs = [...new Set(expected.pages.map((e) => path.join(dir, e.handin, e.zip)))];
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-real-'));
  try {
    const result = await grade({ inputs, out, jobs });
    const rows = expected.pages.map((e) => {
      const g = result.graded.find((x) => x.file.endsWith(e.zip));
      const score = g.pages[e.page]?.score ?? 0;
      const got = score >= 99.95 ? 'pass' : 'fail';
      const text = about(g.reason, e.page);
      const names = (tag) => (patterns[tag] ?? [tag]).every((re) => new RegExp(re, 'i').test(text));
      const tags = e.mistakes ?? [];
      const d = g.pages[e.page]?.diagnosis;
      const named = d?.matches[0]?.map((m) => m.id) ?? [];
      return {
        handin: e.handin,
        page: e.page,
        expected: e.expected,
        got,
        score,
        tags,
        told: tags.filter(names),
        named,
        partial: Boolean(d?.partial),
        agree: got === e.expected && tags.every(names),
        reason: text.trim(),
      };
    });
    return { rows, seconds: result.seconds, diagnosis: result.diagnosis };
  } finally {
    fs.rmSync(out, { recursive: true, force: true });
  }
}
