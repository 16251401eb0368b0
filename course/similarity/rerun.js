// The similarity page alone, for a class already graded (npm run similarity): the hand-ins are
// opened as the grader opens them (openInputs; Moodle's downloads unpacked by expandBulks into
// a temporary folder), nothing is rendered, and `out`/similarity.html is written again, with
// pages from elsewhere when given; the grades, report.html and the feedback stay as the grading
// wrote them. The hand-ins get the grader's ids (h001, ... in the same order), so report.html's
// links still lead to its sections.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { openInputs, studentSources } from '../grade/handins.js';
import { expandBulks } from '../moodle/submissions.js';
import { writeSimilarity, outsideMatches } from './write.js';

/**
 * similarityOnly({ inputs, against (readOutside()'s, or null), out, root }) -> { file, handins,
 * outside (outsideMatches()'s result, or null), notes }.
 */
export async function similarityOnly({ inputs, against = null, out = 'grading', root }) {
  const opened = await openInputs(inputs, root);
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-similarity-'));
  try {
    const { handins, submissions, notes } = await expandBulks(opened.handins, work, opened.pages.kit);
    const graded = handins.map((h, i) => {
      const relative = path.relative(process.cwd(), h.file);
      return {
        id: `h${String(i + 1).padStart(3, '0')}`,
        file: relative && !relative.startsWith('..') ? relative : h.file,
        rejected: h.rejected || h.crashed || '',
        readme: h.readme,
        sources: h.rejected || h.crashed ? undefined : studentSources(h),
        name: submissions[i]?.name ?? path.basename(h.file),
      };
    });
    const outside = against ? outsideMatches({ graded, kit: opened.pages.kit, against }) : null;
    fs.mkdirSync(out, { recursive: true });
    const file = writeSimilarity({ out, graded, kit: opened.pages.kit, label: (g) => g.name, outside });
    return { file, handins: graded.length, outside, notes };
  } finally {
    fs.rmSync(work, { recursive: true, force: true });
  }
}
