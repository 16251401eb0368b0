// The inspector's copy of the student's fragment shader: parse, insert a capture of the chosen
// variable right after the chosen statement (inside a loop, guarded by the loop's index for one
// iteration), end main by writing the captured value, generate. The student's text is never
// changed: the copy is compiled beside it (the inspector's passes). The approach is that of
// webgl-shader-editor and three.js sandbox's shader debugger (a value written as the fragment's
// output); the value is read back from a float target, not from 8-bit colour.
// Pure: the parser ({ parse, generate } of @shaderfrog/glsl-parser) is passed in, so Node tests
// run it and the page loads it only when the inspector is used.

import { inspectorError } from './errors.js';
import { listVariables, findVariable } from './variables.js';
import {
  GLOBALS,
  OUTPUT,
  START,
  VERTEX_GLOBALS,
  VERTEX_START,
  CARRIED_FRAGMENT,
  MARK,
  matrixFunction,
  pack,
  vertexCapture,
} from './glsl.js';
import { parseOptions, syntaxError } from '../glsl-parse.js';

/** How the inspector parses (parseOptions): fragment stage built-ins known, warnings quiet, offsets kept. */
export const PARSE_OPTIONS = parseOptions('fragment');
const OPTIONS = { fragment: PARSE_OPTIONS, vertex: parseOptions('vertex') };

/** The statements of `text`, parsed as the body of a function. */
function statements(parser, text, stage = 'fragment') {
  return parser.parse(`void labInspectSnippet() {\n${text}\n}\n`, OPTIONS[stage]).program[0].body.statements;
}

/**
 * The tree of `source` (a `stage` shader) and its variables; throws `inspector: ...` when the
 * parser cannot read it.
 */
export function analyse(parser, source, stage = 'fragment') {
  let ast;
  try {
    ast = parser.parse(source, OPTIONS[stage]);
  } catch (error) {
    const { line, message } = syntaxError(error);
    const where = line === null ? '' : ` (line ${line})`;
    throw inspectorError(
      'unreadable',
      { stage, line: line ?? undefined, message },
      `inspector: could not read the ${stage} shader${where}: ${message}; fix the shader (Reload) or choose no variable`,
      { cause: error },
    );
  }
  return { ast, variables: listVariables(ast, source, stage) };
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
 * Puts `make()`'s statements before every `return` of a function body (`list`), however deep:
 * main may end early, and the value captured before must still be written. A `return` that is
 * the whole body of an `if`, `else` or loop becomes a block holding them.
 */
function beforeReturns(parser, list, make) {
  const slot = (node) => {
    if (node?.type !== 'return_statement') return walk(node) ?? node;
    return statements(parser, `{ ${make()} return; }`)[0];
  };
  function walk(node) {
    if (!node || typeof node !== 'object') return node;
    if (node.type === 'compound_statement') inList(node.statements);
    else if (node.type === 'if_statement') {
      node.body = slot(node.body);
      if (Array.isArray(node.else)) node.else = node.else.map((n) => (n && n.type !== 'keyword' ? slot(n) : n));
      else if (node.else) node.else = slot(node.else);
    } else if (['for_statement', 'while_statement', 'do_statement'].includes(node.type)) node.body = slot(node.body);
    else if (node.type === 'switch_statement' && Array.isArray(node.statements)) inList(node.statements);
    return node;
  }
  function inList(nodes) {
    for (let i = 0; i < nodes.length; i++) {
      if (nodes[i]?.type === 'return_statement') {
        const added = statements(parser, make());
        nodes.splice(i, 0, ...added);
        i += added.length;
      } else walk(nodes[i]);
    }
  }
  inList(list);
}

const mainOf = (ast) => ast.program.find((n) => n.type === 'function' && n.prototype.header.name.identifier === 'main' && n.body);

/** Declarations go before the first function of the tree. */
function declareFirst(parser, ast, text, stage) {
  const firstFunction = ast.program.findIndex((n) => n.type === 'function');
  ast.program.splice(firstFunction, 0, ...parser.parse(text, OPTIONS[stage]).program);
}

/**
 * The instrumented shaders for `choice` ({ variable: id or name, at, iteration }) of `sources`
 * ({ vertex, fragment }, or the fragment shader's text alone): a fragment shader's variable is
 * captured in a copy of the fragment shader, a vertex shader's (its id starts 'vertex:') in a
 * copy of the vertex shader, carried to a fragment shader of the inspector's. `iteration` -1
 * captures every time the statement runs (the last one stays), k >= 0 only when the loop index
 * is k; for an array uniform it is the element read (0 when -1). Returns { source (the
 * fragment shader), vertex (null: the lesson's), variable, point } or throws `inspector: ...`
 * naming what to do.
 */
export function instrument(parser, sources, { variable: wanted, at = 0, iteration = -1 }) {
  const { vertex = null, fragment } = typeof sources === 'string' ? { fragment: sources } : sources;
  const stages = { fragment: analyse(parser, fragment, 'fragment') };
  let variable = findVariable(stages.fragment.variables, wanted);
  // The vertex shader is read only for a variable the fragment shader does not have.
  if (vertex !== null && !variable) stages.vertex = analyse(parser, vertex, 'vertex');
  const all = [...stages.fragment.variables, ...(stages.vertex?.variables ?? [])];
  variable ??= findVariable(all, wanted);
  if (!variable) {
    const which = vertex === null ? 'the fragment shader has' : 'the shaders have';
    const list = all.map((v) => v.id).join(', ') || '(none)';
    throw inspectorError(
      'noVariable',
      { name: wanted, list },
      `inspector: ${which} no variable '${wanted}' to show; choose one of ${list}`,
    );
  }
  const { stage } = variable;
  const { ast } = stages[stage];
  const point = pointOf(variable, at);
  const main = mainOf(ast);
  if (!main) throw inspectorError('noMain', { stage }, `inspector: the ${stage} shader has no main(); add one`);
  const element = variable.array !== null ? `${variable.name}[${Math.max(0, iteration)}]` : variable.name;
  const packed = pack(element, variable);
  let capture = stage === 'vertex' ? vertexCapture(packed) : `${MARK} = ${packed}; labInspectHit = true;`;
  if (iteration >= 0 && point.loop && variable.array === null) capture = `if (${point.loop} == ${iteration}) { ${capture} }`;
  // Capture first: the start and the end of main go in after it, so its index still holds.
  point.list.splice(point.at, 0, ...statements(parser, capture, stage));
  main.body.statements.unshift(...statements(parser, stage === 'vertex' ? VERTEX_START : START, stage));
  if (stage === 'fragment') {
    beforeReturns(parser, main.body.statements, () => OUTPUT);
    main.body.statements.push(...statements(parser, OUTPUT));
  }
  declareFirst(parser, ast, (stage === 'vertex' ? VERTEX_GLOBALS : GLOBALS) + (variable.columns ? matrixFunction(variable) : ''), stage);
  const copy = parser.generate(ast);
  return stage === 'vertex' ? { source: CARRIED_FRAGMENT, vertex: copy, variable, point } : { source: copy, vertex: null, variable, point };
}
