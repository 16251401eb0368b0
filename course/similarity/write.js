// grading/similarity.html from a grading's results: the shaders the grader kept of each hand-in
// it opened (grade()'s graded[].sources, at the lines of the student's own file) against the kit
// skeleton it composed them into (grade()'s kit), so no hand-in is opened again for it.
import fs from 'node:fs';
import path from 'node:path';
import { LESSONS } from '../../lesson/pages.js';
import { findShaderTags } from '../../lesson/shader-tags.js';
import { compareHandins } from './compare.js';
import { similarityHtml } from './report.js';

/** The kit skeleton's shaders, in the shape compareHandins() takes. */
export function kitSources(kit) {
  return Object.fromEntries(
    LESSONS.map((page) => [
      page,
      Object.fromEntries(
        findShaderTags(kit[page])
          .filter((t) => t.id)
          .map((t) => [t.id, { text: t.text, firstLine: t.line }]),
      ),
    ]),
  );
}

/**
 * Writes `out`/similarity.html over every graded hand-in that opened (`graded`: grade()'s), each
 * named by `label(graded)`; returns the file's path.
 */
export function writeSimilarity({ out, graded, kit, label }) {
  const compared = graded.filter((g) => !g.rejected && g.sources).map((g) => ({ id: g.id, label: label(g), sources: g.sources }));
  const file = path.join(out, 'similarity.html');
  fs.writeFileSync(file, similarityHtml(compareHandins(compared, kitSources(kit)), compared.length));
  return file;
}
