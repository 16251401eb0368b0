// The page's shader tags: their text when the page starts, and "Reload shaders": read the page's
// own file again and take the shader tags out of it, so a student sees an edit without a page
// reload that would lose dropped files and the camera.

import { shaderSources } from '../lesson/shader-tags.js';

/** { vertex, fragment } out of `find(id)` (a tag's text or null), or an error naming the missing id. */
function pick(ids, find) {
  const read = (id) => {
    const text = find(id);
    if (text === null || text === undefined) throw new Error(`shaders: no <script id="${id}"> in the page: the lesson needs one`);
    return text;
  };
  return { vertex: read(ids.vertex), fragment: read(ids.fragment) };
}

/** The text of the script tags `ids` ({ vertex, fragment }) in `doc`. */
export function readSources(ids, doc = document) {
  return pick(ids, (id) => doc.getElementById(id)?.textContent);
}

/** The text of the script tags `ids` in the page at `url`, fetched anew and read as the grader reads a hand-in. */
export async function fetchShaderSources(url, ids) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  const sources = shaderSources(await response.text());
  return pick(ids, (id) => sources[id]);
}
