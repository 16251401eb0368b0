// The inspector's copy of the student's fragment shader: parse, insert a capture of the chosen
// variable right after the chosen statement (inside a loop, guarded by the loop's index for one
// iteration), end main by writing the captured value, generate. The student's text is never
// changed: the copy is compiled beside it (js/inspector/passes.js). The approach is that of
// webgl-shader-editor and three.js sandbox's shader debugger (a value written as the fragment's
// output); the value is read back from a float target, not from 8-bit colour.
// Pure: the parser ({ parse, generate } of @shaderfrog/glsl-parser) is passed in, so Node tests
// run it and the page loads it only when the inspector is used.

import { inspectorError } from './errors.js';
import { listVariables, findVariable } from './variables.js';
import { GLOBALS, OUTPUT, START, pack } from './glsl.js';
import { parseOptions, syntaxError } from '../glsl-parse.js';

/** How the inspector parses (js/glsl-parse.js): fragment stage built-ins known, warnings quiet, offsets kept. */
export const PARSE_OPTIONS = parseOptions('fragment');

/** The statements of `text`, parsed as the body of a function. */
function statements(parser, text) {
  return parser.parse(`void labInspectSnippet() {\n${text}\n}\n`, PARSE_OPTIONS).program[0].body.statements;
}

/** The tree of `source` and its variables; throws `inspector: ...` when the parser cannot read it. */
export function analyse(parser, source) {
  let ast;
  try {
    ast = parser.parse(source, PARSE_OPTIONS);
  } catch (error) {
    const { line, message } = syntaxError(error);
    const where = line === null ? '' : ` (line ${line})`;
    throw inspectorError(
      'unreadable',
      { line: line ?? undefined, message },
      `inspector: could not read the fragment shader${where}: ${message}; fix the shader (Reload) or choose no variable`,
      { cause: error },
    );
  }
  return { ast, variables: listVariables(ast, source) };
}

/**
 * The point a choice captures at: `at` 1..n the n-th point of the variable, 0 (or past the end)
 * the last one, where the value is final.
 */
export function pointOf(variable, at = 0) {
  const n = variable.points.length;
  return variable.points[at >= 1 && at <= n ? at - 1 : n - 1];
}

/**
 * The instrumented source for `choice` ({ variable: id or name, at, iteration }): `iteration`
 * -1 captures every time the statement runs (the last one stays), k >= 0 only when the loop
 * index is k; for an array uniform it is the element read (0 when -1). Returns { source,
 * variable, point } or throws `inspector: ...` naming what to do.
 */
export function instrument(parser, source, { variable: wanted, at = 0, iteration = -1 }) {
  const { ast, variables } = analyse(parser, source);
  const variable = findVariable(variables, wanted);
  if (!variable) {
    const list = variables.map((v) => v.id).join(', ') || '(none)';
    throw inspectorError(
      'noVariable',
      { name: wanted, list },
      `inspector: the fragment shader has no variable '${wanted}' to show; choose one of ${list}`,
    );
  }
  const point = pointOf(variable, at);
  const main = ast.program.find((n) => n.type === 'function' && n.prototype.header.name.identifier === 'main' && n.body);
  if (!main) throw inspectorError('noMain', {}, 'inspector: the fragment shader has no main(); add one');
  const element = variable.array !== null ? `${variable.name}[${Math.max(0, iteration)}]` : variable.name;
  let capture = `${'labInspectValue'} = ${pack(element, variable)}; labInspectHit = true;`;
  if (iteration >= 0 && point.loop && variable.array === null) capture = `if (${point.loop} == ${iteration}) { ${capture} }`;
  // Capture first: the start and the end of main go in after it, so its index still holds.
  point.list.splice(point.at, 0, ...statements(parser, capture));
  main.body.statements.unshift(...statements(parser, START));
  main.body.statements.push(...statements(parser, OUTPUT));
  const firstFunction = ast.program.findIndex((n) => n.type === 'function');
  ast.program.splice(firstFunction, 0, ...parser.parse(GLOBALS, PARSE_OPTIONS).program);
  return { source: parser.generate(ast), variable, point };
}
