// The handlers that turn a state key into a change of the scene. Each row of js/keys.js names
// one of these (`apply`); a plugin's row brings its own function. A handler resolves to true
// (the change took), false (it was refused: the caller restores the state) or null (a newer
// change of the same key superseded it while it loaded).

import { VertexNormalsHelper } from 'three/addons/helpers/VertexNormalsHelper.js';
import { VertexTangentsHelper } from 'three/addons/helpers/VertexTangentsHelper.js';
import { uniformsOf, toUniform } from './keys.js';
import { LIGHTS } from './material.js';
import { loadMesh, loadTexture, loadCubeMap, meshUrl, defaultDiffuse, flatNormalMap, release } from './assets.js';

// Texture keys: what loads them (given the renderer: a cube map is copied on the GPU, js/assets.js),
// what stands in for "none", the message when a load fails.
const TEXTURES = {
  texture: { none: defaultDiffuse, load: loadTexture, error: 'badImage' },
  normalMap: { none: flatNormalMap, load: loadTexture, error: 'badImage' },
  envMap: { none: () => null, load: loadCubeMap, error: 'badCube' },
};
// Line helpers: key -> what draws them and the attribute they need.
const HELPERS = {
  normals: { make: (mesh, size) => new VertexNormalsHelper(mesh, size, 0xffff00), attribute: 'normal' },
  showTangents: { make: (mesh, size) => new VertexTangentsHelper(mesh, size, 0x00ffff), attribute: 'tangent' },
};

// What loading() gives when a newer change of the same key started while it loaded.
const SUPERSEDED = Symbol('superseded');

/** The names a row of js/keys.js may give as `apply`. */
export const HANDLER_NAMES = [
  'lights',
  'mesh',
  'texture',
  'environment',
  'axes',
  'material',
  'helpers',
  'uniform',
  'camera',
  'frame',
  'start',
];

/** The handler of a row, or an error naming the key: a key nobody applies is a bug, not a no-op. */
export function handlerName(key, row) {
  if (typeof row.apply === 'function' || HANDLER_NAMES.includes(row.apply)) return row.apply;
  throw new Error(`keys: '${key}' has apply ${JSON.stringify(row.apply)}; use one of ${HANDLER_NAMES.join(', ')} or a function`);
}

/**
 * The handlers of one page. `scene` is js/scene.js's lesson scene, `viewer` js/viewer.js's,
 * `messages` js/messages.js's, `t` the translator, `state` the page state, `rows` its schema.
 * Returns apply(key, file?): file is a File a student dropped, else state[key] is applied.
 */
export function createApplier({ scene, viewer, messages, t, state, rows, tangents }) {
  const { mesh } = scene;
  const latest = {}; // key -> token of the newest load, so a slow old load cannot win a race
  const helpers = {};

  function updateHelpers() {
    for (const [key, { make, attribute }] of Object.entries(HELPERS)) {
      if (helpers[key]) {
        viewer.scene.remove(helpers[key]);
        helpers[key].dispose();
        helpers[key] = null;
      }
      if (!state[key] || !mesh.geometry.attributes[attribute]) continue;
      helpers[key] = make(mesh, state.normalLength);
      viewer.scene.add(helpers[key]);
    }
    return true;
  }

  /**
   * Runs a load under a "Loading …" line: { value } when it loaded (value may be null: "none"),
   * SUPERSEDED when a newer change of the key started meanwhile, false (with the key's message)
   * when it failed.
   */
  async function loading(key, name, load, onError) {
    const token = {};
    latest[key] = token;
    const line = messages.show(t('loading', { file: name }), { kind: 'info' });
    try {
      const value = await load();
      return latest[key] === token ? { value } : SUPERSEDED;
    } catch (error) {
      if (latest[key] !== token) return SUPERSEDED;
      onError(error);
      return false;
    } finally {
      line.remove();
    }
  }

  async function applyMesh(key, file) {
    const name = file?.name ?? state.mesh;
    const loaded = await loading(
      'mesh',
      name,
      async () => (!file && (await scene.meshSource?.(state))) || loadMesh(file ?? meshUrl(state.mesh), { tangents }),
      (error) => messages.show(t('badObj', { file: name, reason: error.message }), { kind: 'error' }),
    );
    if (loaded === false || loaded === SUPERSEDED) return loaded === false ? false : null;
    const { geometry, info } = loaded.value;
    release(mesh.geometry);
    mesh.geometry = geometry;
    updateHelpers();
    scene.meshInfo = info;
    messages.show(t('meshInfo', { file: info.name, vertices: info.vertices, triangles: info.triangles }), { kind: 'notice' });
    if (info.generatedUVs) messages.show(t('generatedUVs', { file: info.name }), { kind: 'info' });
    if (info.generatedNormals) messages.show(t('generatedNormals', { file: info.name }), { kind: 'info' });
    return true;
  }

  async function applyTexture(key, file) {
    const uniform = scene.uniform(rows[key].uniform);
    if (!uniform) return true; // the shaders do not sample it: nothing is loaded
    const slot = TEXTURES[key];
    const value = state[key];
    const name = file?.name ?? value;
    const loaded = await loading(
      key,
      name,
      async () => (file || value !== 'none' ? slot.load(file ?? value, viewer.renderer) : slot.none()),
      () => messages.show(t(slot.error, { file: name }), { kind: 'error' }),
    );
    if (loaded === false || loaded === SUPERSEDED) return loaded === false ? false : null;
    const texture = loaded.value; // null: no cube map
    // Uploaded now, not at the next draw, so a frame that settles a Promise samples it.
    if (texture) viewer.renderer.initTexture(texture);
    release(uniform.value);
    uniform.value = texture;
    if (key === 'envMap') scene.environment?.update(texture, state.showEnvironment);
    return true;
  }

  const handlers = {
    lights: (key) => {
      scene.resize(key, (state.lights ?? LIGHTS).length);
      return true;
    },
    mesh: applyMesh,
    texture: applyTexture,
    environment: () => {
      scene.environment?.update(scene.uniform(rows.envMap.uniform)?.value ?? null, state.showEnvironment);
      return true;
    },
    axes: () => {
      viewer.axes.visible = state.axes;
      return true;
    },
    material: () => {
      scene.updateMaterial();
      return true;
    },
    helpers: updateHelpers,
    uniform: (key) => {
      for (const name of uniformsOf(rows[key])) {
        const uniform = scene.uniform(name);
        if (uniform) uniform.value = toUniform(rows[key], state[key]);
      }
      return true;
    },
    camera: () => {
      viewer.setCamera(state.camera);
      return true;
    },
    // Read before every frame (fixLights) or once at start (size, ui, lang).
    frame: () => true,
    start: () => true,
  };

  return function apply(key, file) {
    const how = handlerName(key, rows[key]);
    return typeof how === 'function' ? how(key, file) : handlers[how](key, file);
  };
}
