// What lab.inspect() and lab.probe() say about the variable shown, in the shapes the pages' test
// API documents (README, "Inspector"): the choice as the page state holds it, and the value read
// at a pixel as the variable's type has it (a matrix's as its columns and the vector drawn).

import { describeVariables } from './variables.js';
import { valueOf, vectorOf } from './choice.js';

/** The variable shown, for lab.inspect(): `built` ({ variable, point }) as chosen in `state`. */
export function chosenOf(built, state) {
  return {
    id: built.variable.id,
    type: built.variable.type,
    point: describeVariables([built.variable])[0].points[built.variable.points.indexOf(built.point)],
    stage: built.variable.stage,
    iteration: state.inspectIteration,
    as: state.inspectAs,
    ...(built.variable.columns ? { column: state.inspectColumn, vector: vectorOf(state.inspectVector) } : {}),
    range: state.inspectRange,
  };
}

/**
 * lab.probe()'s answer at CSS pixel (x, y): what the passes `found` there, of `variable` (the
 * one shown, or null); a matrix's value is its columns, and `shown` the vector drawn.
 */
export function probeAnswer(variable, found, x, y) {
  const reached = variable && found.reached;
  return {
    x,
    y,
    covered: found.covered,
    reached: found.reached,
    variable: variable?.id ?? null,
    type: variable?.type ?? null,
    value: reached ? (variable.columns ? found.columns.map((c) => c.slice(0, variable.size)) : valueOf(variable, found.value)) : null,
    ...(variable?.columns ? { shown: reached ? valueOf(variable, found.value) : null } : {}),
    inputs: found.inputs,
  };
}
