// The inspector and the file watcher on a lesson page: their parts made and joined (legend,
// panel folder, hovering probe), so js/lab.js only plugs them in. Their rows apply themselves
// through the `inspector` and `watcher` made here.

import { KEYS } from '../keys.js';
import { inspectVariable } from '../apply.js';
import { createInspector } from './inspector.js';
import { createInspectLegend } from './legend.js';
import { createWatcher } from './watch.js';

export { watchByDefault } from './watch.js';

// The inspector's rows, in row order: those it applies.
const INSPECTED = Object.keys(KEYS).filter((key) => KEYS[key].apply === inspectVariable);

// Shift+arrows move the keyboard probe this many CSS pixels (Shift+Alt+arrows: one).
const PROBE_STEP = 8;
const PROBE_KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

// Iterations a panel offers; the URL and lab.set take any (one past the loop shows "not reached").
const ITERATIONS = 8;

/**
 * viewer, scene, shaders, messages, state, t: the page's parts. panel(): the page's panel (or
 * null). Returns { inspector, watcher, panelOptions }.
 */
export function createPageInspector({ viewer, scene, shaders, messages, state, t, panel }) {
  const legend = createInspectLegend(document.body, { t, state, pageLine: shaders.pageLine });
  let shownChoices = '';
  const inspector = createInspector({
    viewer,
    scene,
    shaders,
    state,
    onChange: () => {
      legend.update(inspector);
      // The dropdowns follow the shader's variables and the chosen one's statements.
      const now = JSON.stringify([
        inspector.list.map((v) => v.id),
        inspector.points().map((p) => p.text),
        inspector.built?.variable.columns,
      ]);
      if (now !== shownChoices) {
        shownChoices = now;
        panel()?.setChoices();
      }
      iterationRow();
    },
  });
  // The iteration menu only where it means something: a statement in a loop, or an array's element.
  function iterationRow() {
    const built = inspector.built;
    const row = panel()
      ?.gui.controllersRecursive()
      .find((c) => c.property === 'inspectIteration');
    row?.show(Boolean(built && (built.point.loop || built.variable.array !== null)));
  }
  const watcher = createWatcher({
    reload: () => shaders.reload(),
    say: (key) => messages.show(t(key), { kind: 'notice' }),
  });

  function choices(key) {
    if (key === 'inspect') {
      const list = inspector.list;
      const stage = (v) => (v.stage === 'vertex' ? `${t('inspect_vertex')} · ` : '');
      const entries = list.map((v) => [`${stage(v)}${v.scope === 'global' ? v.kind : v.scope} · ${v.name} (${v.type})`, v.id]);
      if (state.inspect && !list.some((v) => v.id === state.inspect)) entries.push([state.inspect, state.inspect]);
      return { [t('inspect_none')]: '', ...Object.fromEntries(entries) };
    }
    if (key === 'inspectAt') {
      const points = inspector.points();
      const shown = inspector.list.find((v) => v.id === state.inspect)?.stage ?? 'fragment';
      const label = (p) => t('inspect_statement', { line: shaders.pageLine(shown, p.line), text: p.text.slice(0, 48) });
      return { [t('inspect_last')]: 0, ...Object.fromEntries(points.map((p, i) => [label(p), i + 1])) };
    }
    if (key === 'inspectColumn') {
      const columns = inspector.built?.variable.columns || 4;
      return {
        ...Object.fromEntries(Array.from({ length: columns }, (_, k) => [t('inspect_column', { k }), k])),
        [t('inspect_product')]: -1,
      };
    }
    if (key === 'inspectIteration') {
      return { [t('inspect_every')]: -1, ...Object.fromEntries(Array.from({ length: ITERATIONS }, (_, k) => [String(k), k])) };
    }
    return null;
  }

  // Hovering or tapping the mesh shows the value there, read from a float target; so do
  // Shift+arrows on the focused canvas, from its centre, with a mark where they point.
  let queued = null;
  const canvas = viewer.renderer.domElement;
  const mark = Object.assign(document.createElement('div'), { className: 'lab-probe-mark', hidden: true });
  document.body.appendChild(mark);
  let cursor = null;
  const probeAt = (event) => {
    if (!inspector.active) return;
    if (event.type !== 'keydown') mark.hidden = true;
    queued = [event.offsetX, event.offsetY];
    requestAnimationFrame(() => {
      if (!queued) return;
      const [x, y] = queued;
      queued = null;
      legend.showProbe(inspector.probe(Math.round(x), Math.round(y)), inspector);
    });
  };
  canvas.addEventListener('pointermove', probeAt);
  canvas.addEventListener('pointerdown', probeAt);
  canvas.addEventListener('keydown', (event) => {
    const step = PROBE_KEYS[event.key];
    if (!event.shiftKey || !step || !inspector.active) return;
    event.preventDefault();
    const { width, height, left, top } = canvas.getBoundingClientRect();
    const by = event.altKey ? 1 : PROBE_STEP;
    cursor ??= [Math.floor(width / 2), Math.floor(height / 2)];
    cursor = [Math.min(width - 1, Math.max(0, cursor[0] + step[0] * by)), Math.min(height - 1, Math.max(0, cursor[1] + step[1] * by))];
    Object.assign(mark.style, { left: `${left + cursor[0]}px`, top: `${top + cursor[1]}px` });
    mark.hidden = false;
    probeAt({ type: 'keydown', offsetX: cursor[0], offsetY: cursor[1] });
  });

  return {
    inspector,
    watcher,
    panelOptions: {
      keys: INSPECTED,
      choices,
      status: legend.status,
      onOpen: async () => {
        await inspector.variables();
        panel()?.setChoices();
        iterationRow();
      },
    },
  };
}
