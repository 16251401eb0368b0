// The research room's plugin for a lesson page, installed by the research entry (index.js): the
// accuracy / speed variants, the error view, the frame-time readout, strict math,
// and lab.geometryPass(). It never touches the student's text or material: a variant is a
// material of its own that the mesh wears instead (the scene's choice of material, wrapped), the
// tessellated sphere comes through the page's own mesh row (wrapped), and strict math is added
// when three.js compiles the lesson's program (Material.onBeforeCompile).

import { showMesh } from '../../js/apply.js';
import { RESEARCH_KEYS, RESEARCH_FOLDERS, RESEARCH_STRINGS, isDefault } from './keys.js';
import { buildVariant, describeSpec, sphereMesh, SHADER_KEYS } from './variants.js';
import { withStrictMath } from './strict-math.js';

// page -> the function that applies a research key on it.
const appliers = new WeakMap();

/** Installs the variants into a page (js/lab.js createLab's parts). */
function install(page) {
  const { state, scene, viewer, shaders, messages, tangents, rows } = page;
  const { lesson } = page.config;
  const offered = new Set(Object.keys(RESEARCH_KEYS).filter((k) => !RESEARCH_KEYS[k].lessons || RESEARCH_KEYS[k].lessons.includes(lesson)));
  // error-view.js and stats.js draw with the page's viewer, mesh and lesson material.
  const parts = { viewer, mesh: scene.mesh, material: scene.material, t: page.t };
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
  // Where the mesh would wear the lesson's material, it wears the variant's.
  const chooseMaterial = scene.updateMaterial;
  scene.updateMaterial = () => {
    chooseMaterial();
    const variant = current?.variant?.material;
    if (variant && scene.mesh.material === scene.material) {
      scene.mesh.material = variant;
      variant.wireframe = state.wireframe;
    }
  };

  // The bundled sphere at another tessellation goes through the page's own mesh pipeline. What
  // the mesh row last asked for is kept, so a change of both keys loads the mesh once.
  let meshFor = null; // the sphereSegments of the newest mesh load
  const loadMeshFile = rows.mesh.apply;
  rows.mesh = {
    ...rows.mesh,
    apply(p, key, file) {
      if (file) return loadMeshFile(p, key, file);
      meshFor = state.sphereSegments;
      if (state.mesh !== 'sphere' || !(state.sphereSegments > 0)) return loadMeshFile(p, key);
      return showMesh(p, state.mesh, () => sphereMesh(state.sphereSegments, { tangents }));
    },
  };
  // Strict math is added to the student's text as three.js compiles it, when the key is on; the
  // cache key keeps one program each way.
  scene.material.onBeforeCompile = (shader) => {
    if (!state.strictMath) return;
    shader.vertexShader = withStrictMath(shader.vertexShader);
    shader.fragmentShader = withStrictMath(shader.fragmentShader);
  };
  scene.material.customProgramCacheKey = () => (state.strictMath ? 'strictMath' : '');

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
    if (key === 'strictMath') scene.material.needsUpdate = true;
    if (key === 'sphereSegments') {
      if (state.mesh !== 'sphere' || meshFor === state.sphereSegments) return true;
      return page.control.applyKeys(['mesh']).then((took) => took.mesh);
    }
    if (SHADER_KEYS.includes(key)) rebuild();
    if (key === 'errorView' && (state.errorView || errorView)) {
      errorView ??= (await import('./error-view.js')).createErrorView(parts, { referenceGeometry });
      errorView.setEnabled(state.errorView);
    }
    if (key === 'stats' && (state.stats || stats)) {
      stats ??= (await import('./stats.js')).createStats(parts, { label: () => describeSpec(spec()) });
      stats.setEnabled(state.stats);
    }
    return true;
  }
  appliers.set(page, apply);

  /** Float render of the mesh's geometry. */
  page.lab.geometryPass = (options) => import('./geometry-pass.js').then((m) => m.geometryPass(page.lab, options));
}

/** The one apply function of the research rows: the page's research applies the key. */
const applyResearch = (page, key) => appliers.get(page)(key);

export default {
  name: 'research',
  keys: Object.fromEntries(Object.entries(RESEARCH_KEYS).map(([key, row]) => [key, { ...row, apply: applyResearch }])),
  folders: RESEARCH_FOLDERS,
  strings: RESEARCH_STRINGS,
  install,
};
