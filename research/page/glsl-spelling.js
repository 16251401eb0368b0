// How the fp16 rewrite spells what it does not change: a type with its array sizes, a qualifier,
// a preprocessor line, a function's header. These hold no value to round, so they are written
// back as the shader had them, from @shaderfrog/glsl-parser's tree (its generate() where the
// tree's own text is enough). Pure, no DOM.

import * as parser from '@shaderfrog/glsl-parser';

const tokenOf = (node) => node?.token ?? node?.literal ?? node?.identifier ?? '';
/** A type_specifier's text: `vec3`, `float[2]` (the size's text given by `size`). */
export const typeText = (t, size) =>
  `${tokenOf(t.specifier)}${(t.quantifier ?? []).map((q) => `[${q.expression ? size(q.expression) : ''}]`).join('')}`;
export const qualifierText = (q) => tokenOf(q) || q.qualifier?.token || parser.generate(q).trim();
/** A preprocessor line as written, continuations joined and a trailing comment dropped. */
export const directive = (node) =>
  node.line
    .replace(/\\\r?\n/g, ' ')
    .replace(/\/\/.*$/, '')
    .trimEnd();

/** A function's header, spelled as before: `vec3 to_sRGB(vec3 linear)`, `void main()`. */
export function header(prototype) {
  const { returnType, name } = prototype.header;
  const words = [...(returnType.qualifiers ?? []).map(qualifierText), typeText(returnType.specifier, parser.generate), name.identifier];
  const params = (prototype.parameters ?? []).map((p) =>
    [
      ...(p.qualifier ?? []).map(qualifierText),
      typeText(p.specifier, parser.generate),
      p.identifier?.identifier,
      ...(p.quantifier ?? []).map((q) => `[${q.expression ? parser.generate(q.expression).trim() : ''}]`),
    ]
      .filter(Boolean)
      .join(' '),
  );
  return `${words.join(' ')}(${params.join(' , ')})`;
}
