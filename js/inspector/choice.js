// From the inspect keys of the page state (js/keys.js) to what the inspector draws: which
// variable, after which statement and in which iteration, and how its value is coloured.
// Pure: no DOM, so Node tests check the rules.

import { SHOWS } from './glsl.js';
import { inspectorError } from './errors.js';

/** What instrument() needs from the state. */
export const captureOf = (state) => ({ variable: state.inspect, at: state.inspectAt, iteration: state.inspectIteration });

const PICKS = { x: 0, y: 1, z: 2, w: 3, length: 4 };

/**
 * How a value of `variable` ({ base, size }) is shown under `as` (inspectAs): { show, pick } for
 * the uniforms labInspectShow and labInspectPick (js/inspector/glsl.js), or throws `inspector:`
 * when the variable has no such component.
 */
export function showOf(variable, as = 'auto') {
  // A matrix shows a vector (a column, or the matrix times a vector) of as many rows.
  const { base, size } = variable;
  if (as in PICKS) {
    if (PICKS[as] < 4 && PICKS[as] >= size)
      throw inspectorError(
        'noComponent',
        { name: variable.name, type: variable.type, as },
        `inspector: ${variable.name} is a ${variable.type}, it has no .${as}; choose another component`,
      );
    return { show: SHOWS.scale, pick: PICKS[as] };
  }
  if (size === 1) return base === 'bool' ? { show: SHOWS.bool, pick: 0 } : { show: SHOWS.scale, pick: 0 };
  return { show: as === 'raw' || base === 'bool' ? SHOWS.raw : SHOWS.encoded, pick: 0 };
}

/** The half-width R of the signed scale -R..R: the fixed range, else the largest |value| seen (1 if none). */
export function scaleOf(range, survey) {
  if (range !== 'auto') return Number(range);
  const largest = Math.max(Math.abs(survey?.min ?? 0), Math.abs(survey?.max ?? 0));
  return largest > 0 && Number.isFinite(largest) ? largest : 1;
}

/** The inspectVector text ('0,0,1') as the four components of labInspectVector, missing ones 0. */
export function vectorOf(text) {
  const parts = String(text).split(',').map(Number);
  return [0, 1, 2, 3].map((k) => (Number.isFinite(parts[k]) ? parts[k] : 0));
}

/** A probed vec4 as the variable's own value: a number, a boolean, an integer, or an array. */
export function valueOf(variable, vec4) {
  const parts = vec4.slice(0, variable.size).map((x) => (variable.base === 'bool' ? x > 0.5 : variable.base === 'int' ? Math.round(x) : x));
  return variable.size === 1 ? parts[0] : parts;
}
