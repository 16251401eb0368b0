// startLab(): what a lesson page calls after its shaders. It builds the viewer and the lesson's
// scene, reads the state from the URL, applies it, builds the panel and exposes the test API as
// window.lab (README, "Test API"). Each part is its own module; this file only tells the story,
// in two halves: createLab() makes the page's parts, runLab() starts them. An entry of another
// room that draws the lesson its own way runs the same two halves with its rows added between
// them, so nothing here knows of it.

import { KEYS, FOLDERS } from './keys.js';
import { createSchema } from './params.js';
import { pickLanguage, translator } from './i18n.js';
import { createViewer } from './viewer.js';
import { createMessages } from './messages.js';
import { createLessonScene } from './scene.js';
import { createShaders } from './shaders.js';
import { readSources } from './shader-reload.js';
import { createStateControl } from './state.js';
import { createPanel } from './panel.js';
import { createPageTools } from './page-tools.js';
import { createLabApi, labWithoutWebGL } from './lab-api.js';
import { createPageInspector, watchByDefault } from './inspector/page.js';
import { installCanvasKeys } from './canvas-keys.js';

/**
 * config: { lesson: 'phong' | …, controls: [state keys], defaults: {state}, tangents: bool,
 *           vertexShader = 'vertexShader', fragmentShader = 'fragmentShader' (script ids) }
 * The uniforms are those of the rows (KEYS) that the shaders declare (the lesson material's).
 */
export const startLab = (config) => runLab(createLab(config));

/**
 * The page's parts, made and joined, nothing applied yet. Returns the page: { config, rows,
 * folders, strings (by language, looked up after the page's own), schema, search, pageDefaults,
 * state, t, messages, viewer, scene, shaders, inspector, watcher, control, panelKeys,
 * buildPanel(), lab }; the rows' apply functions are given it. Without WebGL 2,
 * only { config, lab }.
 */
export function createLab(config) {
  const rows = { ...KEYS };
  const folders = { ...FOLDERS };
  const strings = {};
  const schema = createSchema(rows);
  const search = location.search; // kept: rows added later read their values from it
  // Watching the file is on for a student's tab, off for tools and frames (watchByDefault).
  const pageDefaults = { watch: watchByDefault(), ...config.defaults };
  const { state } = schema.parse(search, pageDefaults);
  const lang = pickLanguage(state.lang, navigator.languages ?? []);
  const t = translator(lang, strings);
  document.documentElement.lang = lang;
  document.body.classList.toggle('lab-no-ui', !state.ui);
  const pageName =
    location.pathname
      .split('/')
      .pop()
      .replace(/\.html?$/, '') || 'lab';
  const messages = createMessages(document.body, { dismissLabel: t('dismiss'), warningsLabel: (n) => t('warnings', { n }) });

  let viewer;
  try {
    viewer = createViewer(document.body, { size: state.size, antialias: state.antialias });
  } catch (error) {
    messages.show(t('noWebGL', { reason: error.message }), { kind: 'error' });
    return { config, lab: labWithoutWebGL(config, messages.errors[0]) };
  }
  installCanvasKeys(viewer, { label: t('canvasLabel') });
  const ids = { vertex: config.vertexShader ?? 'vertexShader', fragment: config.fragmentShader ?? 'fragmentShader' };
  const sources = readSources(ids);
  const tangents = Boolean(config.tangents);
  const scene = createLessonScene({ viewer, sources, rows, state, tangents, t });
  const page = { config, rows, folders, strings, schema, search, pageDefaults, state, lang, t, messages, viewer, scene, tangents };
  page.shaders = createShaders({
    ids,
    sources,
    scene,
    viewer,
    messages,
    t,
    pageName,
    lang,
    reapply: (keys) => page.control.applyKeys(keys, { draw: false }),
  });
  let panel = null;
  const inspecting = createPageInspector({ viewer, scene, shaders: page.shaders, messages, state, t, panel: () => panel });
  page.inspector = inspecting.inspector;
  page.watcher = inspecting.watcher;
  page.control = createStateControl({
    schema,
    page,
    state,
    pageDefaults,
    after: () => panel?.refresh(),
    render: () => viewer.requestRender(),
  });
  const { control } = page;
  page.tools = createPageTools({
    viewer,
    scene,
    pageName,
    messages,
    t,
    reload: () => page.shaders.reload(),
    setCamera: (camera) => control.set({ camera }),
    loadFile: (slot, file) => control.loadFile(slot, file),
  });
  page.panelKeys = [...config.controls, 'watch'];
  page.buildPanel = () => {
    panel?.destroy();
    if (!state.ui) return;
    panel = createPanel({
      rows,
      folders,
      keys: page.panelKeys,
      state,
      lang,
      t,
      actions: page.tools.actions,
      debugViews: scene.debugViews,
      set: control.set,
      onLoad: page.tools.pickFile,
      inspector: inspecting.panelOptions,
    });
  };
  page.lab = createLabApi({
    config,
    viewer,
    scene,
    shaders: page.shaders,
    control,
    messages,
    state,
    loadFile: page.tools.loadFile,
    inspector: page.inspector,
  });
  return page;
}

/** Starts a page createLab() made: the URL's problems said, the panel built, every row applied. */
export function runLab(page) {
  const { lab, viewer } = page;
  if (!viewer) return (window.lab = lab);
  const { schema, search, pageDefaults, messages, t, state, control, rows } = page;
  lab.ready = (async () => {
    const { problems, unknown } = schema.parse(search, pageDefaults);
    for (const problem of problems) messages.show(t('badValue', { problem }), { kind: 'notice' });
    const params = new URLSearchParams(search);
    for (const key of unknown) messages.show(t('notAnOption', { key, value: params.get(key) }), { kind: 'notice' });
    page.tools.acceptDrops(page.config.controls);
    viewer.controls.addEventListener('change', () => {
      state.camera = viewer.camera.position.toArray();
      control.updateUrl();
    });
    page.buildPanel();
    await Promise.all([control.applyKeys(Object.keys(rows)), page.shaders.lint()]);
    await page.shaders.settled();
  })();
  window.lab = lab;
  return lab;
}
