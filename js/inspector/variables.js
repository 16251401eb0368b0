// The variables of a shader a student may doubt, read from its syntax tree
// (@shaderfrog/glsl-parser, parsed with includeLocation): the locals of each function and loop,
// the function parameters, the shader's own uniforms, and its inputs and outputs (in a fragment
// shader the varyings it reads; in a vertex shader the attributes it reads and the varyings it
// writes), each with the statements that set it (a declaration with a value, an assignment `=`,
// `+=`, `.xy *=`, `++`). The handout's
// debugging advice ("Consideraciones adicionales: Debugging") is to show such a value as colour;
// the instrumenter inserts the capture after one of these statements.
// Pure: no DOM, so Node tests run it on the lessons' shaders.

import { TYPES, MATRICES } from './types.js';
import { typeName, qualifiersOf, textOf, assigned } from './syntax.js';

/** The prefix of a vertex shader variable's id: a colon is in no GLSL name, so no id clashes. */
export const VERTEX_PREFIX = 'vertex:';

/**
 * The variables of `ast` (parsed from `source`, a `stage` shader), in the order they are
 * declared: [{ id, name, type, base, size, columns (a matrix's, else 0), stage, kind ('uniform' |
 * 'varying' | 'attribute' | 'output' | 'parameter' | 'loop index' | 'local'), scope ('global', a
 * function's name, or 'for' inside a loop), array (its length's text, or null), line, points:
 * [{ line, text, loop }] }]; a vertex shader's ids start with VERTEX_PREFIX. A point is a place
 * its value can be captured: after a statement that sets it, or on entry (uniforms, varyings
 * and attributes on entry to main, a parameter on entry to its function, a loop index at the top
 * of each iteration); a vertex shader's outputs only after the statements that write them.
 * `loop` is the index of the innermost loop around it, when that loop declares one. Each point
 * also holds `list` and `at`, where in this tree the instrumenter puts a capture.
 */
export function listVariables(ast, source, stage = 'fragment') {
  const variables = [];
  const ids = new Map(); // id -> how many so far, so a second loop's `l` is 'for 2.l'
  const globals = [];
  let mainBody = null;

  function add(name, specified, { kind, scope, array = null, line }) {
    const type = typeName(specified);
    if (!TYPES[type]) return null;
    const base = `${stage === 'vertex' ? VERTEX_PREFIX : ''}${scope === 'global' ? name : `${scope}.${name}`}`;
    const seen = ids.get(base) ?? 0;
    ids.set(base, seen + 1);
    const variable = {
      id: seen ? `${base}#${seen + 1}` : base,
      name,
      type,
      base: TYPES[type][0],
      size: TYPES[type][1],
      columns: MATRICES[type]?.columns ?? 0,
      stage,
      kind,
      scope,
      array,
      line,
      points: [],
    };
    variables.push(variable);
    return variable;
  }

  // A global's kind by its qualifiers; `in` and `out` are GLSL ES 3.00's words for attribute
  // and varying in a vertex shader, for varying in a fragment shader.
  function globalKind(qualifiers) {
    if (qualifiers.includes('uniform')) return 'uniform';
    if (stage === 'vertex') {
      if (qualifiers.some((q) => q === 'attribute' || q === 'in')) return 'attribute';
      if (qualifiers.some((q) => q === 'varying' || q === 'out')) return 'output';
      return null;
    }
    return qualifiers.some((q) => q === 'varying' || q === 'in') ? 'varying' : null;
  }

  function declare(list, blocks, context, statement) {
    const qualifiers = qualifiersOf(list.specified_type);
    for (const d of list.declarations ?? []) {
      const array = d.quantifier?.[0]?.expression ? textOf(source, d.quantifier[0].expression) : null;
      const kind = context.scope === 'global' ? globalKind(qualifiers) : 'local';
      if (!kind || (qualifiers.includes('const') && context.scope === 'global')) continue;
      const variable = add(d.identifier.identifier, list.specified_type, {
        kind,
        scope: context.scope,
        array,
        line: d.identifier.location.start.line,
      });
      if (!variable) continue;
      blocks[blocks.length - 1].set(variable.name, variable);
      // An output holds nothing on entry: it is seen after the statements that write it.
      if (kind !== 'local' && kind !== 'output') globals.push(variable);
      else if (d.initializer && statement) variable.points.push(point(statement, context, source));
    }
  }

  const lookup = (blocks, name) => {
    for (let i = blocks.length - 1; i >= 0; i--) if (blocks[i].has(name)) return blocks[i].get(name);
    return null;
  };

  function point({ node, list, at }, context) {
    return { line: node.location.start.line, text: textOf(source, node), loop: context.loop, list, at };
  }

  // Walks the statements of one block; `context`: { scope, loop }.
  function block(statements, blocks, context) {
    blocks.push(new Map());
    statements.forEach((node, index) => statement(node, { list: statements, at: index + 1 }, blocks, context));
    blocks.pop();
  }

  function statement(node, place, blocks, context) {
    if (!node) return;
    switch (node.type) {
      case 'declaration_statement':
        if (node.declaration?.type === 'declarator_list') declare(node.declaration, blocks, context, { node, ...place });
        return;
      case 'expression_statement': {
        const name = assigned(node.expression);
        const variable = name && lookup(blocks, name);
        // Only where a statement can follow it: a braced block's list, not `if (c) x = 1.0;`.
        if (variable && place.list && variable.kind !== 'uniform') variable.points.push(point({ node, ...place }, context));
        return;
      }
      case 'compound_statement':
        block(node.statements, blocks, context);
        return;
      case 'if_statement':
        statement(node.body, {}, blocks, context);
        // `else` is [keyword, statement] in the tree.
        statement(
          [node.else].flat().find((n) => n && n.type !== 'keyword'),
          {},
          blocks,
          context,
        );
        return;
      case 'for_statement':
      case 'while_statement':
      case 'do_statement':
        loop(node, blocks, context);
        return;
      default:
    }
  }

  function loop(node, blocks, context) {
    const loops = (context.loops ?? 0) + 1;
    const inner = { scope: loops === 1 && context.scope !== 'for' ? 'for' : context.scope, loop: null, loops };
    blocks.push(new Map());
    const init = node.init?.type === 'declarator_list' ? node.init : null;
    const index = init?.declarations?.[0]?.identifier?.identifier ?? null;
    const body = node.body?.type === 'compound_statement' ? node.body : null;
    if (init) {
      const variable = add(index, init.specified_type, { kind: 'loop index', scope: inner.scope, line: init.location.start.line });
      if (variable) {
        blocks[blocks.length - 1].set(index, variable);
        if (body)
          variable.points.push({
            line: body.location.start.line,
            text: `${index} (top of each iteration)`,
            loop: index,
            list: body.statements,
            at: 0,
            entry: true,
          });
      }
    }
    inner.loop = index;
    if (body) block(body.statements, blocks, inner);
    else statement(node.body, {}, blocks, inner);
    blocks.pop();
  }

  const top = [new Map()];
  for (const node of ast.program) {
    if (node.type === 'declaration_statement' && node.declaration?.type === 'declarator_list')
      declare(node.declaration, top, { scope: 'global' });
    if (node.type !== 'function' || !node.body) continue;
    const scope = node.prototype.header.name.identifier;
    const blocks = [...top, new Map()];
    const body = node.body.statements;
    if (scope === 'main') mainBody = body;
    for (const p of node.prototype.parameters ?? []) {
      if (!p.identifier) continue;
      const variable = add(p.identifier.identifier, p, { kind: 'parameter', scope, line: p.identifier.location.start.line });
      if (!variable) continue;
      blocks[blocks.length - 1].set(variable.name, variable);
      variable.points.push({
        line: node.body.location.start.line,
        text: `${variable.name} (on entry to ${scope})`,
        loop: null,
        list: body,
        at: 0,
        entry: true,
      });
    }
    block(body, blocks, { scope, loop: null });
  }
  // Uniforms, varyings and attributes hold one value through the whole shader: read it on entry to main.
  if (mainBody) {
    for (const v of globals)
      v.points.push({ line: v.line, text: `${v.name} (on entry to main)`, loop: null, list: mainBody, at: 0, entry: true });
  }
  return variables.filter((v) => v.points.length > 0);
}

/** The variable `wanted` names: its id ('main.n', 'for.l', 'vUv'), else the first of that name. */
export function findVariable(variables, wanted) {
  return variables.find((v) => v.id === wanted) ?? variables.find((v) => v.name === wanted) ?? null;
}

/** What the list gives a tool or a test (lab.inspect()): the variables without tree references. */
export function describeVariables(variables) {
  return variables.map(({ points, ...v }) => ({
    ...v,
    points: points.map(({ line, text, loop, entry = false }) => ({ line, text, loop, entry })),
  }));
}
