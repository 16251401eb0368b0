// The kit's lesson pages, computed from the solution pages at the repository root. The kit
// builder writes them; the grader composes hand-ins into them, so both use this one function
// and a hand-in is always graded against the kit the students got from the same commit.
import fs from 'node:fs';
import path from 'node:path';
import { PAGES } from '../../lesson/pages.js';
import { stripSolutions } from './markers.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';

/**
 * { solution: { page: text }, kit: { page: text }, blocks: { page: n } } for every page.
 * Throws (MarkerError, naming file and line) before returning anything if any page is bad.
 */
export function readKitPages(root) {
  const solution = {};
  const kit = {};
  const blocks = {};
  for (const page of PAGES) {
    const file = path.join(root, page);
    let text;
    try {
      text = fs.readFileSync(file, 'utf8');
    } catch {
      throw new Error(`pages: ${file} is missing; the kit needs all of ${PAGES.join(', ')}`);
    }
    const stripped = stripSolutions(text, page);
    solution[page] = text;
    kit[page] = stripped.text;
    blocks[page] = stripped.blocks;
  }
  return { solution, kit, blocks };
}

/**
 * Whether `solutionPage` is `kitPage` with the solution's shader text put in its shader tags:
 * true when every solution block lies inside a shader (stripSolutions deletes blocks
 * wherever they are). The grader then swaps hand-ins' shaders into the solution page itself.
 */
export function onlyShadersDiffer(kitPage, solutionPage) {
  try {
    return replaceShaders(kitPage, shaderSources(solutionPage)) === solutionPage;
  } catch {
    return false; // the kit page has a shader tag the solution page lacks
  }
}
