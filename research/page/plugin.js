// The research room's plugin for a lesson page (js/plugins.js is the extension point): the
// accuracy / speed variants (research/page/variants.js), the error view, the frame-time readout,
// strict math, and lab.geometryPass(). Tools load it with
// `window.labPlugins = ['/research/page/plugin.js']` before the page starts
// (infra/open-page.js's `plugins` option), or `await lab.extend((await import(url)).default)`.
// It never touches the student's material: a variant is a material of its own that the page
// wears instead (scene.setOverride), and strict math wraps the sources at compile time.

import { RESEARCH_KEYS, RESEARCH_FOLDERS, RESEARCH_STRINGS, isDefault } from './keys.js';
import { buildVariant, describeSpec, sphereMesh, SHADER_KEYS } from './variants.js';
import { withStrictMath } from './strict-math.js';

// The page this module was installed into (a page loads it once) applies the rows' keys.
let applyOnPage = async () => true;

/** Installs the variants into a page. host: what js/lab.js gives a plugin. */
function install(host) {
  const { state, scene, viewer, shaders, messages, lesson, tangents } = host;
  const offered = new Set(Object.keys(RESEARCH_KEYS).filter((k) => !RESEARCH_KEYS[k].lessons || RESEARCH_KEYS[k].lessons.includes(lesson)));
  // error-view.js and stats.js draw with the page's viewer, mesh and lesson material.
  const page = { viewer, mesh: scene.mesh, material: scene.material, t: host.t };
  let current = null; // { variant, key }
  let errorView = null;
  let stats = null;
  let referenceSphere = null;

  const spec = () => Object.fromEntries(SHADER_KEYS.filter((k) => offered.has(k)).map((k) => [k, state[k]]));
  const specKey = () =>
    JSON.stringify([spec(), state.strictMath, scene.material.vertexShader, scene.material.fragmentShader, scene.material.defines]);

  function rebuild() {
    const key = specKey();
    if (current?.key === key) return;
    current?.variant?.dispose();
    current = { key, variant: null };
    if (describeSpec(spec()) !== 'lesson') {
      try {
        current.variant = buildVariant(scene.material, spec(), {
          sources: shaders.sources,
          strictMath: state.strictMath,
          renderer: viewer.renderer,
        });
      } catch (error) {
        messages.show(error.message, { kind: 'error', group: 'variants' });
      }
    }
    scene.updateMaterial();
  }
  scene.setOverride(() => current?.variant?.material ?? null);

  // The bundled sphere at another tessellation goes through the page's own mesh pipeline. What
  // the mesh handler last asked for is kept, so a change of both keys loads the mesh once.
  let meshFor = null; // the sphereSegments of the newest mesh load
  scene.meshSource = () => {
    meshFor = state.sphereSegments;
    return state.mesh === 'sphere' && state.sphereSegments > 0 ? sphereMesh(state.sphereSegments, { tangents }) : null;
  };
  // Strict math wraps the student's text when the key is on (the wrapper reads the state).
  shaders.addWrapper((source) => (state.strictMath ? withStrictMath(source) : source));

  /** Geometry the error view's reference is drawn on: the bundled sphere stands for any tessellation. */
  function referenceGeometry() {
    if (state.mesh !== 'sphere' || !state.sphereSegments) return scene.mesh.geometry;
    referenceSphere ??= sphereMesh(64, { tangents }).geometry;
    return referenceSphere;
  }

  // Before every frame, in this order: follow a reloaded shader, a new light count or a new
  // texture; then the error view's passes; then the stats clock starts.
  viewer.onBeforeRender(() => {
    rebuild();
    current?.variant?.sync();
    stats?.frameStarts();
    errorView?.draw();
  });

  async function apply(key) {
    if (!offered.has(key) && !isDefault(key, state[key])) {
      messages.show(`research plugin: ${key}=${state[key]} is not offered on ${lesson}; ignored`, { kind: 'notice' });
      return true;
    }
    if (key === 'strictMath') shaders.compile();
    if (key === 'sphereSegments') {
      if (state.mesh !== 'sphere' || meshFor === state.sphereSegments) return true;
      return host.reapply(['mesh']).then((took) => took.mesh);
    }
    if (SHADER_KEYS.includes(key)) rebuild();
    if (key === 'errorView' && (state.errorView || errorView)) {
      errorView ??= (await import('./error-view.js')).createErrorView(page, { referenceGeometry });
      errorView.setEnabled(state.errorView);
    }
    if (key === 'stats' && (state.stats || stats)) {
      stats ??= (await import('./stats.js')).createStats(page, { label: () => describeSpec(spec()) });
      stats.setEnabled(state.stats);
    }
    return true;
  }
  applyOnPage = apply;

  /** Float render of the mesh's geometry (research/page/geometry-pass.js). */
  host.lab.geometryPass = (options) => import('./geometry-pass.js').then((m) => m.geometryPass(host.lab, options));
}

export default {
  name: 'research',
  keys: Object.fromEntries(Object.entries(RESEARCH_KEYS).map(([key, row]) => [key, { ...row, apply: (k) => applyOnPage(k) }])),
  folders: RESEARCH_FOLDERS,
  strings: RESEARCH_STRINGS,
  install,
};
