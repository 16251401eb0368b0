// The address of a lesson page: the page's file beside `base`, its state in the query string
// (README "Test API": every key a page reads from its URL). One builder for the tools that open
// pages, the grader, the hand-in page's self-check and the links that reopen a scene.

/** `${base}/${page}?${params}`, the keys in the order given; null and undefined values left out. */
export function lessonUrl(base, page, params = {}) {
  const query = new URLSearchParams();
  for (const [key, value] of Object.entries(params)) {
    if (value !== undefined && value !== null) query.set(key, String(value));
  }
  const text = query.toString();
  return `${String(base).replace(/\/+$/, '')}/${page.replace(/^\/+/, '')}${text ? `?${text}` : ''}`;
}

/** The `size` key, 'WxH' in pixels -> { width, height }: the one parser of it, the page's and the tools'. */
export function parseSize(size) {
  const match = /^(\d+)x(\d+)$/.exec(String(size));
  if (!match) throw new Error(`url: size must be WIDTHxHEIGHT in pixels, e.g. 512x512, got ${JSON.stringify(size)}`);
  return { width: Number(match[1]), height: Number(match[2]) };
}

/**
 * The address parameters that reopen a grading scene as a person looks at it: the scene's own
 * `params` at the grading `size`, the panel on, in `lang`, and `inspect` (the inspector's keys,
 * README "Test API": inspect, inspectAs, ...) when a diagnosis names a quantity it can show.
 * Give the result to lessonUrl().
 */
export function sceneParams(scene, { size, lang, inspect } = {}) {
  return { ...scene.params, ...(inspect ?? {}), size, ui: '1', lang };
}
