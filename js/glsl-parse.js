// The one way the project parses GLSL: @shaderfrog/glsl-parser, with the options every reader
// needs (the stage's built-ins known, so gl_FragColor is not "undeclared"; warnings quiet, since
// a lesson's NUM_LIGHTS is defined by three.js, not in the text; node locations kept, so a tool
// can say at which line). The inspector's instrumenting, the shader lint and the research
// room's GLSL rewrites share it.
// Pure: the parser ({ parse } of the package) is passed in, so a page loads it only when a tool
// needs it and Node tests pass the package itself.

/** The parser's options for one shader stage ('vertex', 'fragment' or 'either'). */
export const parseOptions = (stage = 'fragment') => ({ quiet: true, stage, includeLocation: true });

/** Where a syntax error of the parser is and what it says: { line (or null), message }. */
export function syntaxError(error) {
  // Peggy's message starts with "Error: " and ends with the source excerpt: its first line is kept.
  const message = String(error?.message ?? error)
    .split('\n')[0]
    .replace(/^Error: /, '')
    .replace(/\.$/, '');
  return { line: error?.location?.start?.line ?? null, message };
}

/**
 * The tree of `source`, or an Error `${name}: line N: message; ${hint}` (the parser's error as
 * its cause) when the parser cannot read it.
 */
export function parseGlsl(parser, source, { stage = 'fragment', name = 'glsl-parse', hint = 'fix the shader' } = {}) {
  try {
    return parser.parse(source, parseOptions(stage));
  } catch (error) {
    const { line, message } = syntaxError(error);
    throw new Error(`${name}: ${line === null ? '' : `line ${line}: `}${message}; ${hint}`, { cause: error });
  }
}
