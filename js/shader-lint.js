// Warnings a GLSL compiler does not give (ANGLE and SwiftShader stay silent about them) but
// that usually mean a half-finished lesson: a varying the fragment shader reads that the vertex
// shader never writes, a varying written and never read, a uniform declared and never used.
// A text scan, not a parser: comments are removed first, and a name counts as used when it
// appears anywhere outside its own declaration. It runs on every page open and every Reload, so
// it stays a few regular expressions: the project's GLSL parser (@shaderfrog's) is a
// half-megabyte module that takes longer to load and to read two lesson shaders than the rest of
// a page open spends in script, and a student who never inspects a variable never needs it. The
// declarations read here are held equal to the parser's on the lessons' shaders
// (the GLSL readers' unit test).

// A varying or uniform declaration (GLSL ES 1.00, section 4.3): qualifier, optional precision,
// type, then one or more names, each with an optional array size, up to the ';'.
const DECLARATION =
  /\b(varying|uniform)\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+\s*(?:\[[^\]]*\])?(?:\s*,\s*\w+\s*(?:\[[^\]]*\])?)*)\s*;/g;
const NAME = /(\w+)\s*(?:\[[^\]]*\])?/g;

/** The text without comments, with line breaks kept so positions still map to lines. */
export function stripComments(source) {
  return source.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, (c) => ' '.repeat(c.length));
}

/** The varying and uniform declarations of comment-free code: [{ qualifier, name, line }]. */
export function declarations(code) {
  return [...code.matchAll(DECLARATION)].flatMap((m) => {
    const start = m.index + m[0].lastIndexOf(m[2]);
    return [...m[2].matchAll(NAME)].map((n) => ({
      qualifier: m[1],
      name: n[1],
      line: code.slice(0, start + n.index).split('\n').length,
    }));
  });
}

const uses = (code, name) => (code.match(new RegExp(`\\b${name}\\b`, 'g')) ?? []).length;
const assigned = (code, name) => new RegExp(`\\b${name}\\s*(\\.\\w+)?\\s*([-+*/]?=)(?!=)`).test(code);

/**
 * The names each shader tag of `html` says the page gives (`data-given="a b"`: what the kit
 * declares for the student to use): { vertex: Set, fragment: Set } for the tags `ids`.
 */
export function givenNames(html, ids) {
  const of = (id) => {
    const tag = new RegExp(`<script[^>]*\\bid=["']${id}["'][^>]*>`).exec(String(html))?.[0] ?? '';
    return new Set((/\bdata-given=["']([^"']*)["']/.exec(tag)?.[1] ?? '').split(/\s+/).filter(Boolean));
  };
  return { vertex: of(ids.vertex), fragment: of(ids.fragment) };
}

/**
 * Lints one vertex/fragment pair. Returns [{ stage, line, code, name }] with `code` one of
 * 'varyingNeverWritten', 'varyingNeverRead', 'uniformUnused'; `line` is the line in that
 * stage's source. A declaration of `given[stage]` (a Set of names) is the page's, not the
 * student's: it is not warned about (a fresh kit page uses none of them yet).
 */
export function lintShaders({ vertex, fragment }, { given = {} } = {}) {
  const code = { vertex: stripComments(vertex), fragment: stripComments(fragment) };
  const found = [];
  for (const stage of ['vertex', 'fragment']) {
    for (const { qualifier, name, line } of declarations(code[stage])) {
      if (qualifier === 'uniform' && uses(code[stage], name) < 2) found.push({ stage, line, code: 'uniformUnused', name });
    }
  }
  const vertexVaryings = new Map(
    declarations(code.vertex)
      .filter((d) => d.qualifier === 'varying')
      .map((d) => [d.name, d]),
  );
  for (const { qualifier, name, line } of declarations(code.fragment)) {
    if (qualifier !== 'varying') continue;
    const written = vertexVaryings.has(name) && assigned(code.vertex, name);
    if (uses(code.fragment, name) >= 2 && !written) found.push({ stage: 'fragment', line, code: 'varyingNeverWritten', name });
  }
  for (const [name, { line }] of vertexVaryings) {
    if (assigned(code.vertex, name) && uses(code.fragment, name) < 2) found.push({ stage: 'vertex', line, code: 'varyingNeverRead', name });
  }
  return found.filter((w) => !given[w.stage]?.has(w.name));
}
