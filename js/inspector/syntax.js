// What the variable list reads from a node of @shaderfrog/glsl-parser's tree (parsed with
// includeLocation): a declaration's type name and qualifiers, a statement's own text, and the
// variable an assignment or an increment writes. The tree's shapes are the parser's, so they are
// read here once rather than where the list walks the statements.

export const typeName = (specified) => specified?.specifier?.specifier?.token ?? specified?.specifier?.token ?? null;
export const qualifiersOf = (specified) => (specified?.qualifiers ?? []).map((q) => q.token ?? q.qualifier?.token).filter(Boolean);
// A node's range ends after the whitespace and comments that follow it (the parser keeps them
// with the last token): those are not the statement's text.
export const textOf = (source, node) =>
  source
    .slice(node.location.start.offset, node.location.end.offset)
    .replace(/\/\*[\s\S]*?\*\//g, ' ')
    .replace(/\/\/[^\n]*/g, ' ')
    .trim()
    .replace(/\s+/g, ' ');

/** The variable an assignment or ++/-- writes: the identifier under swizzles and indices. */
function target(expression) {
  let node = expression;
  while (node && node.type !== 'identifier') {
    if (node.type === 'field_selection' || node.type === 'postfix' || node.type === 'unary' || node.type === 'group')
      node = node.expression ?? node.left;
    else return null;
  }
  return node?.identifier ?? null;
}

/** The name an expression statement sets, if it is an assignment or an increment. */
export function assigned(expression) {
  if (!expression) return null;
  if (expression.type === 'assignment') return target(expression.left);
  if (expression.type === 'postfix' && /^(\+\+|--)$/.test(expression.postfix?.literal ?? '')) return target(expression.expression);
  if (expression.type === 'unary' && /^(\+\+|--)$/.test(expression.operator?.literal ?? '')) return target(expression.expression);
  return null;
}
