// The page's shader tags: their text when the page starts, and "Reload shaders": read the page's
// own file again and take the shader tags out of it, so a student sees an edit without a page
// reload that would lose dropped files and the camera.

/** The text of the script tags `ids` ({ vertex, fragment }) in `doc`, or an error naming the missing id. */
export function readSources(ids, doc = document) {
  const read = (id) => {
    const tag = doc.getElementById(id);
    if (!tag) throw new Error(`shaders: no <script id="${id}"> in the page: the lesson needs one`);
    return tag.textContent;
  };
  return { vertex: read(ids.vertex), fragment: read(ids.fragment) };
}

/** The text of the script tags `ids` in the page at `url`, fetched anew. */
export async function fetchShaderSources(url, ids) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  return readSources(ids, new DOMParser().parseFromString(await response.text(), 'text/html'));
}
