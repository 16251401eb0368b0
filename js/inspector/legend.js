// What the inspector says on the page: over the canvas, the chosen variable, its colour scale
// with the range, the flat colours of NaN, +Inf, -Inf and "not reached" with how many pixels
// have each, and the probed pixel; in the panel's Inspect folder, the same status and the
// inspector's own errors (a copy that did not compile, a variable that is gone after Reload).

import { COLOURS, SHOWS } from './glsl.js';
import { showOf, vectorOf } from './choice.js';
import { errorText } from './errors.js';

const css = ([r, g, b]) => `rgb(${[r, g, b].map((c) => Math.round(c * 255)).join(',')})`;
/** A float32 printed so it reads back as the same float32 (9 significant digits). */
export const full = (x) =>
  typeof x === 'number' && Number.isFinite(x) && !Number.isInteger(x) ? String(Number(x.toPrecision(9))) : String(x);
const vector = (v) => (Array.isArray(v) ? `(${v.map(full).join(', ')})` : full(v));
/** What a matrix shows under the state: its column k, or M times the chosen vector. */
const matrixPart = (variable, state) =>
  state.inspectColumn >= 0 && state.inspectColumn < variable.columns
    ? `[${state.inspectColumn}]`
    : ` · ${vector(vectorOf(state.inspectVector).slice(0, variable.columns))}`;

function element(tag, className, text = '') {
  const node = document.createElement(tag);
  node.className = className;
  node.textContent = text;
  return node;
}

function swatch(colour, label, checker = false) {
  const item = element('span', 'lab-inspect-key');
  const box = element('span', 'lab-inspect-swatch');
  box.style.background = checker
    ? `repeating-conic-gradient(${css([COLOURS.missed[0], COLOURS.missed[0], COLOURS.missed[0]])} 0 25%, ${css([COLOURS.missed[1], COLOURS.missed[1], COLOURS.missed[1]])} 0 50%) 0 0 / 8px 8px`
    : css(colour);
  item.append(box, label);
  return item;
}

/**
 * The legend over the canvas and the status in the panel; update(inspector) redraws both.
 * pageLine(stage, line): a line of that stage's shader as the HTML file numbers it.
 */
export function createInspectLegend(container, { t, state, pageLine = (stage, line) => line }) {
  const box = element('div', 'lab-inspect');
  box.hidden = true;
  container.appendChild(box);
  const status = element('div', 'lab-inspect-status');
  let probed = null;

  function scale(survey, range) {
    const bar = element('div', 'lab-inspect-bar');
    bar.style.background = `linear-gradient(to right, ${css(COLOURS.negative)}, #000, ${css(COLOURS.positive)})`;
    const ticks = element('div', 'lab-inspect-ticks');
    ticks.append(element('span', '', full(-range)), element('span', '', '0'), element('span', '', full(range)));
    const seen =
      survey?.min === null || !survey ? t('inspect_noValues') : t('inspect_seen', { min: full(survey.min), max: full(survey.max) });
    return [bar, ticks, element('div', '', `${t(state.inspectRange === 'auto' ? 'inspect_rangeAuto' : 'inspect_rangeFixed')} ${seen}`)];
  }

  function draw(inspector) {
    const built = inspector.built;
    const survey = inspector.survey;
    const lines = [];
    if (built) {
      const { variable, point } = built;
      const iteration =
        state.inspectIteration >= 0 && (point.loop || variable.array) ? ` ${t('inspect_iteration', { k: state.inspectIteration })}` : '';
      lines.push(
        element(
          'div',
          'lab-inspect-title',
          `${variable.name}${variable.columns ? matrixPart(variable, state) : ''} (${variable.type}, ${variable.stage === 'vertex' ? `${t('inspect_vertex')}, ` : ''}${variable.scope}) ${t('inspect_after', { text: point.text })}${iteration}`,
        ),
      );
      const { show } = showOf(variable, state.inspectAs);
      if (show === SHOWS.scale) lines.push(...scale(survey, inspector.scale ?? 1));
      else if (show === SHOWS.bool) lines.push(element('div', '', ''), swatch(COLOURS.true, 'true'), swatch(COLOURS.false, 'false'));
      else lines.push(element('div', '', t(show === SHOWS.raw ? 'inspect_raw' : 'inspect_encoded')));
      const counts = survey?.counts ?? {};
      const flat = element('div', 'lab-inspect-flat');
      flat.append(
        swatch(COLOURS.nan, `NaN: ${counts.nan ?? 0}`),
        swatch(COLOURS.posInf, `+Inf: ${counts.posInf ?? 0}`),
        swatch(COLOURS.negInf, `−Inf: ${counts.negInf ?? 0}`),
        swatch(null, `${t('inspect_missed')}: ${(survey?.covered ?? 0) - (survey?.reached ?? 0)}`, true),
      );
      lines.push(flat);
    }
    if (probed) lines.push(element('pre', 'lab-inspect-probe', describeProbe(probed)));
    box.replaceChildren(...lines);
    box.hidden = !built || state.debugView !== 'none'; // a debug view is drawn instead
    status.replaceChildren();
    if (inspector.error) status.append(element('div', 'lab-inspect-error', errorText(inspector.errorInfo, t, pageLine)));
    else if (built) status.append(element('div', '', t('inspect_showing', { name: built.variable.id })));
  }

  function describeProbe(p) {
    if (!p.covered) return t('inspect_probeMiss', { x: p.x, y: p.y });
    // A matrix by columns, one a line, then the vector drawn.
    const shown = p.shown === undefined ? '' : `\n  ${t('inspect_drawn')} ${vector(p.shown)}`;
    const matrix = Array.isArray(p.value?.[0]) ? `\n${p.value.map((c, k) => `  [${k}] ${vector(c)}`).join('\n')}${shown}` : null;
    const value = p.variable ? `${p.variable} = ${p.reached ? (matrix ?? vector(p.value)) : t('inspect_missed')}\n` : '';
    const { position, normal, uv, tangent, bitangent } = p.inputs;
    const frame = tangent ? `\ntangent ${vector(tangent)}\nbitangent ${vector(bitangent)}` : '';
    return `(${p.x}, ${p.y}): ${value}position ${vector(position)}\nnormal ${vector(normal)}${frame}\nuv ${vector(uv)}`;
  }

  return {
    /** The element the panel puts in its Inspect folder. */
    status,
    update: draw,
    /** Shows a probe's answer (the inspector's probe()) under the legend. */
    showProbe(answer, inspector) {
      probed = answer;
      draw(inspector);
    },
  };
}
