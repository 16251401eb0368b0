// A mistake (or a correct rewrite) is a list of edits [text in the solution, replacement] made
// inside the shader tags of a lesson page only, so an edit can never reach the page's
// JavaScript; a text that is no longer in the shaders is an error, so a change to the lesson
// pages cannot silently turn a mistake into the solution.
import { findShaderTags } from '../../lesson/shader-tags.js';

/**
 * `html` with `edits` made in the text of its shader tags (every occurrence, in every tag).
 * Throws naming `what` when a text to replace is in none of them.
 */
export function applyEdits(html, edits, what) {
  const tags = findShaderTags(html);
  const texts = tags.map((t) => t.text);
  for (const [from, to] of edits) {
    if (!texts.some((text) => text.includes(from))) {
      throw new Error(`mistakes: ${what}: "${from}" is no longer in the page's shaders; update its edits in course/mistakes/`);
    }
    for (const [i, text] of texts.entries()) texts[i] = text.split(from).join(to);
  }
  let out = '';
  let at = 0;
  tags.forEach((tag, i) => {
    out += html.slice(at, tag.start) + texts[i];
    at = tag.end;
  });
  return out + html.slice(at);
}

/**
 * Whether two lists of edits can be made one after the other: each text the second replaces is
 * still there after the first, and neither touches what the other replaces.
 */
export function editsCompose(a, b) {
  return a.every(([fa]) => b.every(([fb]) => !fa.includes(fb) && !fb.includes(fa)));
}
