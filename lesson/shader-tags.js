// The shader script tags of a lesson page: find them, blank them, swap their text.
// Pure string work, no DOM, so the hand-in page (browser) and the grader (Node) read a page the
// same way. The grader takes ONLY this text out of a student's page and puts it into the pristine
// kit page, so whatever else the student changed never runs.

// A script element runs to the first `</script` whatever is inside it (HTML "script data"
// state), which is what this pattern does too. Attributes are matched separately below.
const SCRIPT = /<script\b([^>]*)>([\s\S]*?)<\/script\s*>/gi;
const SHADER_TYPE = /\btype\s*=\s*["']?x-shader\/x-(vertex|fragment)["']?/i;
const ID = /\bid\s*=\s*["']?([\w-]+)["']?/i;

/**
 * Shader tags in document order: { id, stage, text, start, end, line } where start/end are the
 * offsets of the tag's text in `html` and `line` the 1-based line where the text begins.
 */
export function findShaderTags(html) {
  const tags = [];
  for (const match of html.matchAll(SCRIPT)) {
    const attributes = match[1];
    const type = SHADER_TYPE.exec(attributes);
    if (!type) continue;
    const start = match.index + match[0].indexOf('>') + 1;
    const end = start + match[2].length;
    tags.push({
      id: ID.exec(attributes)?.[1] ?? null,
      stage: type[1].toLowerCase(),
      text: match[2],
      start,
      end,
      line: html.slice(0, start).split('\n').length,
    });
  }
  return tags;
}

/** { id: text } of the page's shader tags that have an id. */
export function shaderSources(html) {
  return Object.fromEntries(
    findShaderTags(html)
      .filter((t) => t.id)
      .map((t) => [t.id, t.text]),
  );
}

/**
 * The page with every shader tag emptied: what must stay the same between the kit and a
 * hand-in, and what the kit manifest stores for each page. Each shader becomes as many empty
 * lines as it had, so line numbers outside the shaders stay the page's own.
 */
export function blankShaders(html) {
  let out = '';
  let at = 0;
  for (const tag of findShaderTags(html)) {
    out += html.slice(at, tag.start) + '\n'.repeat(tag.text.split('\n').length - 1);
    at = tag.end;
  }
  return out + html.slice(at);
}

/**
 * The parts of the page outside the shader tags' text, in order: [{ text, line }] with `line`
 * the page line where each part starts. A page with n shader tags has n + 1 parts.
 */
export function outsideShaders(html) {
  const parts = [];
  let at = 0;
  let line = 1;
  for (const tag of findShaderTags(html)) {
    parts.push({ text: html.slice(at, tag.start), line });
    line = tag.line + tag.text.split('\n').length - 1;
    at = tag.end;
  }
  parts.push({ text: html.slice(at), line });
  return parts;
}

/**
 * `kitHtml` with the text of its shader tags replaced by `sources[id]`. Throws naming the id
 * when the kit page has a tag the sources lack, so a half-composed page is never graded.
 */
export function replaceShaders(kitHtml, sources) {
  let out = '';
  let at = 0;
  for (const tag of findShaderTags(kitHtml)) {
    if (typeof sources[tag.id] !== 'string') {
      throw new Error(`shader tags: no text for the shader tag id="${tag.id}"; pass every id of the kit page`);
    }
    out += kitHtml.slice(at, tag.start) + sources[tag.id];
    at = tag.end;
  }
  return out + kitHtml.slice(at);
}

/**
 * Why a shader's text cannot go into a page, or null. `<!--` and `<script` inside a script
 * element change where the HTML parser ends it ("script data escaped" states), so such text
 * could swallow or reopen the page's own tags; GLSL never needs them.
 */
export function unsafeShaderText(text) {
  if (/<\/?script/i.test(text)) return 'contains "<script" or "</script"';
  if (text.includes('<!--')) return 'contains "<!--"';
  return null;
}
