// How a state key acts on the page, one function per kind of row: each row of the settings table
// carries its own (`apply`), so a value goes from its row straight to where it acts. A function
// is called as apply(page, key, file?) after the state holds the new value (`file`: a File a
// student dropped into the row's slot) and resolves to true (the change took), false (it was
// refused: the caller restores the state) or null (a newer change of the same key superseded it
// while it loaded). `page`: { state, rows, scene, viewer, messages, t, tangents, inspector,
// watcher }, the parts createLab makes.

import { VertexNormalsHelper } from 'three/addons/helpers/VertexNormalsHelper.js';
import { VertexTangentsHelper } from 'three/addons/helpers/VertexTangentsHelper.js';
import { loadMesh, loadTexture, loadCubeMap, meshUrl, defaultDiffuse, flatNormalMap, release } from './assets.js';

/** The uniforms a row feeds: its `uniform`, one name or a list of them (the lights). */
export const uniformsOf = (row) => (row.uniform === undefined ? [] : [row.uniform].flat());

/** What the shader receives for a row's value: 2^value for a log2 slider, else the value. */
export const toUniform = (row, value) => (row.log2 ? 2 ** value : value);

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

// Per page: key -> token of the newest load (a slow old load cannot win a race), and the helpers drawn.
const books = new WeakMap();
const bookOf = (page) => books.get(page) ?? books.set(page, { latest: {}, helpers: {} }).get(page);

/**
 * Runs a load under a "Loading …" line: { value } when it loaded (value may be null: "none"),
 * SUPERSEDED when a newer change of the key started meanwhile, false (with the key's message)
 * when it failed.
 */
async function loading(page, key, name, load, onError) {
  const { latest } = bookOf(page);
  const token = {};
  latest[key] = token;
  const line = page.messages.show(page.t('loading', { file: name }), { kind: 'info' });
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

/** A uniform row (exposure, roughness, bumpiness): sets its uniforms, if the shaders declared them. */
export function setUniform({ rows, state, scene }, key) {
  for (const name of uniformsOf(rows[key])) {
    const uniform = scene.declared[name];
    if (uniform) uniform.value = toUniform(rows[key], state[key]);
  }
  return true;
}

/** An array row with a #define for its length (the lights): one entry per light, which recompiles. */
export function resizeArrays({ scene, state }, key) {
  scene.resize(key, state[key]);
  return true;
}

/** A texture row: loads the image (or its stand-in for none) and binds it to its sampler. */
export async function bindTexture(page, key, file) {
  const { rows, state, scene, viewer, messages, t } = page;
  const uniform = scene.declared[rows[key].uniform];
  if (!uniform) return true; // the shaders do not sample it: nothing is loaded
  const slot = TEXTURES[key];
  const value = state[key];
  const name = file?.name ?? value;
  const loaded = await loading(
    page,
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

/** A helper row (normals, tangents, their length): draws the line helpers again. */
export function drawHelpers(page) {
  const { state, scene, viewer } = page;
  const { helpers } = bookOf(page);
  for (const [key, { make, attribute }] of Object.entries(HELPERS)) {
    if (helpers[key]) {
      viewer.scene.remove(helpers[key]);
      helpers[key].dispose();
      helpers[key] = null;
    }
    if (!state[key] || !scene.mesh.geometry.attributes[attribute]) continue;
    helpers[key] = make(scene.mesh, state.normalLength);
    viewer.scene.add(helpers[key]);
  }
  return true;
}

/**
 * Puts a mesh on the page: `load()` resolves to { geometry, info } (js/mesh.js), shown as `name`
 * while it loads. The mesh row's own function loads a file; another entry may give its own load.
 */
export async function showMesh(page, name, load) {
  const { scene, messages, t } = page;
  const loaded = await loading(page, 'mesh', name, load, (error) =>
    messages.show(t('badObj', { file: name, reason: error.message }), { kind: 'error' }),
  );
  if (loaded === false || loaded === SUPERSEDED) return loaded === false ? false : null;
  const { geometry, info } = loaded.value;
  release(scene.mesh.geometry);
  scene.mesh.geometry = geometry;
  drawHelpers(page);
  scene.meshInfo = info;
  messages.show(t('meshInfo', { file: info.name, vertices: info.vertices, triangles: info.triangles }), { kind: 'notice' });
  if (info.generatedUVs) messages.show(t('generatedUVs', { file: info.name }), { kind: 'info' });
  if (info.generatedNormals) messages.show(t('generatedNormals', { file: info.name }), { kind: 'info' });
  return true;
}

/** The mesh row: a bundled mesh, a path, or the student's dropped file. */
export const loadMeshFile = (page, key, file) =>
  showMesh(page, file?.name ?? page.state.mesh, () => loadMesh(file ?? meshUrl(page.state.mesh), { tangents: page.tangents }));

/** A row that changes which material the mesh wears, or how (debug view, wireframe). */
export function chooseMaterial({ scene }) {
  scene.updateMaterial();
  return true;
}

/** "Show environment": the cube map behind the mesh. */
export function showEnvironment({ scene, state }) {
  scene.environment?.update(scene.declared.environmentMap?.value ?? null, state.showEnvironment);
  return true;
}

/** "Show axes". */
export function showAxes({ viewer, state }) {
  viewer.axes.visible = state.axes;
  return true;
}

/** The camera row: the camera moves there, looking at the origin. */
export function placeCamera({ viewer, state }) {
  viewer.setCamera(state.camera);
  return true;
}

/** An inspect row: the inspector shows the chosen variable as the state says (js/inspector/). */
export const inspectVariable = ({ inspector }) => inspector.apply();

/** The watch row: the page's file is polled while it is on (js/inspector/watch.js). */
export function watchFile({ watcher, state }) {
  watcher.update(state.watch);
  return true;
}
