// The grading folder's similarity.html from a grading's results: the shaders the grader kept of each hand-in
// it opened (grade()'s graded[].sources, at the lines of the student's own file) against the kit
// skeleton it composed them into (grade()'s kit), so no hand-in is opened again for it; and, with
// pages from elsewhere (--against), each hand-in against them (matchOutside).
import fs from 'node:fs';
import path from 'node:path';
import { LESSONS } from '../../lesson/pages.js';
import { findShaderTags } from '../../lesson/shader-tags.js';
import { compareHandins } from './compare.js';
import { matchOutside } from './outside.js';
import { similarityHtml } from './report.js';
import { outsideHtml } from './outside-html.js';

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

const opened = (graded) => graded.filter((g) => !g.rejected && g.sources);

/**
 * The graded hand-ins that opened (`graded`: grade()'s) against `against` (readOutside()'s
 * pages from elsewhere): matchOutside()'s result. Reads the hand-ins, changes none of them.
 */
export function outsideMatches({ graded, kit, against, options }) {
  const handins = opened(graded).map((g) => ({
    id: g.id,
    file: g.file,
    label: path.basename(g.file),
    sources: g.sources,
    readmeSources: g.readme?.fields.sources ?? null,
  }));
  return matchOutside(handins, against, kitSources(kit), options);
}

/**
 * Writes `out`/similarity.html over every graded hand-in that opened (`graded`: grade()'s), each
 * named by `label(graded)`, with `outside` (outsideMatches()'s result, or null) in it; returns
 * the file's path.
 */
export function writeSimilarity({ out, graded, kit, label, outside = null }) {
  const compared = opened(graded).map((g) => ({ id: g.id, label: label(g), sources: g.sources }));
  const byId = new Map(graded.map((g) => [g.id, g]));
  const section = outside ? outsideHtml(outside, (h) => label(byId.get(h.id))) : '';
  const file = path.join(out, 'similarity.html');
  fs.writeFileSync(file, similarityHtml(compareHandins(compared, kitSources(kit)), compared.length, section));
  return file;
}
