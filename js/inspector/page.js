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

// Iterations a panel offers; the URL and lab.set take any (one past the loop shows "not reached").
const ITERATIONS = 8;

/**
 * viewer, scene, shaders, messages, state, t: the page's parts. panel(): the page's panel (or
 * null). Returns { inspector, watcher, panelOptions }.
 */
export function createPageInspector({ viewer, scene, shaders, messages, state, t, panel }) {
  const legend = createInspectLegend(document.body, { t, state });
  let shownChoices = '';
  const inspector = createInspector({
    viewer,
    scene,
    shaders,
    state,
    onChange: () => {
      legend.update(inspector);
      // The dropdowns follow the shader's variables and the chosen one's statements.
      const now = JSON.stringify([inspector.list.map((v) => v.id), inspector.points().map((p) => p.text)]);
      if (now !== shownChoices) {
        shownChoices = now;
        panel()?.setChoices();
      }
    },
  });
  const watcher = createWatcher({
    reload: () => shaders.reload(),
    say: (key) => messages.show(t(key), { kind: 'notice' }),
  });

  function choices(key) {
    if (key === 'inspect') {
      const list = inspector.list;
      const entries = list.map((v) => [`${v.scope === 'global' ? v.kind : v.scope} · ${v.name} (${v.type})`, v.id]);
      if (state.inspect && !list.some((v) => v.id === state.inspect)) entries.push([state.inspect, state.inspect]);
      return { [t('inspect_none')]: '', ...Object.fromEntries(entries) };
    }
    if (key === 'inspectAt') {
      const points = inspector.points();
      return { [t('inspect_last')]: 0, ...Object.fromEntries(points.map((p, i) => [`${i + 1}: ${p.text.slice(0, 48)}`, i + 1])) };
    }
    if (key === 'inspectIteration') {
      return { [t('inspect_every')]: -1, ...Object.fromEntries(Array.from({ length: ITERATIONS }, (_, k) => [String(k), k])) };
    }
    return null;
  }

  // Hovering or tapping the mesh shows the value there, read from a float target.
  let queued = null;
  const canvas = viewer.renderer.domElement;
  const probeAt = (event) => {
    if (!inspector.active) return;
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
      },
    },
  };
}
