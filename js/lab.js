// startLab(): what a lesson page calls after its shaders. It builds the viewer and the lesson's
// scene, reads the state from the URL, applies it, builds the panel and exposes the test API as
// window.lab (README, "Test API"). Each part is its own module; this file only tells the story.

import { KEYS, FOLDERS } from './keys.js';
import { createSchema } from './params.js';
import { pickLanguage, translator } from './i18n.js';
import { createViewer } from './viewer.js';
import { createMessages } from './messages.js';
import { createLessonScene } from './scene.js';
import { createShaders } from './shaders.js';
import { readSources } from './shader-reload.js';
import { createApplier } from './apply.js';
import { createStateControl } from './state.js';
import { createPanel } from './panel.js';
import { createPageTools } from './page-tools.js';
import { requestedPlugins, mergePlugin } from './plugins.js';
import { createLabApi, labWithoutWebGL } from './lab-api.js';
import { createPageInspector, watchByDefault } from './inspector/page.js';
import { installCanvasKeys } from './canvas-keys.js';

/**
 * config: { lesson: 'phong' | …, controls: [state keys], defaults: {state}, tangents: bool,
 *           vertexShader = 'vertexShader', fragmentShader = 'fragmentShader' (script ids) }
 * The uniforms are those of the rows (js/keys.js) that the shaders declare (js/material.js).
 */
export function startLab(config) {
  const rows = { ...KEYS };
  const folders = { ...FOLDERS };
  const strings = {}; // plugins' strings, by language
  const schema = createSchema(rows);
  const search = location.search; // kept: a plugin installed later reads its keys from it
  // Watching the file is on for a student's tab, off for tools and frames (js/inspector/watch.js).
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
    return (window.lab = labWithoutWebGL(config, messages.errors[0]));
  }
  installCanvasKeys(viewer, { label: t('canvasLabel') });
  const ids = { vertex: config.vertexShader ?? 'vertexShader', fragment: config.fragmentShader ?? 'fragmentShader' };
  const sources = readSources(ids);
  const tangents = Boolean(config.tangents);
  const scene = createLessonScene({ viewer, sources, rows, state, tangents, t });
  const shaders = createShaders({
    ids,
    sources,
    scene,
    viewer,
    messages,
    t,
    pageName,
    lang,
    reapply: (keys) => control.applyKeys(keys, { draw: false }),
  });
  let panel = null;
  const inspecting = createPageInspector({ viewer, scene, shaders, messages, state, t, panel: () => panel });
  const applyRow = createApplier({ scene, viewer, messages, t, state, rows, tangents });
  const apply = (key, file) => (inspecting.handles(key) ? inspecting.apply(key) : applyRow(key, file));
  const control = createStateControl({
    schema,
    state,
    pageDefaults,
    apply,
    after: () => panel?.refresh(),
    render: () => viewer.requestRender(),
  });
  const tools = createPageTools({
    viewer,
    scene,
    pageName,
    messages,
    t,
    reload: () => shaders.reload(),
    setCamera: (camera) => control.set({ camera }),
    loadFile: (slot, file) => control.loadFile(slot, file),
  });
  const shown = [...config.controls, 'watch'];

  function buildPanel() {
    panel?.destroy();
    if (!state.ui) return;
    panel = createPanel({
      rows,
      folders,
      keys: shown,
      state,
      lang,
      t,
      actions: tools.actions,
      debugViews: scene.debugViews,
      onChange: (key, value) => control.set({ [key]: value }),
      onLoad: tools.pickFile,
      inspector: inspecting.panelOptions,
    });
  }

  /** Installs a plugin: its keys join the schema, take their URL values, and are applied. */
  async function install(plugin) {
    const offered = mergePlugin(plugin, { rows, folders, strings, lesson: config.lesson });
    const fromUrl = schema.parse(search, pageDefaults).state;
    for (const key of Object.keys(plugin.keys ?? {})) state[key] = fromUrl[key];
    shown.push(...offered);
    await plugin.install({ lesson: config.lesson, tangents, state, viewer, scene, shaders, messages, t, lab, reapply: control.applyKeys });
    return Object.keys(plugin.keys ?? {});
  }
  const extend = async (plugin) => {
    await control.applyKeys(await install(plugin));
    buildPanel();
  };

  const lab = createLabApi({
    config,
    viewer,
    scene,
    shaders,
    control,
    messages,
    state,
    extend,
    loadFile: tools.loadFile,
    inspector: inspecting.inspector,
  });
  lab.ready = (async () => {
    for (const plugin of await requestedPlugins()) await install(plugin);
    const { problems, unknown } = schema.parse(search, pageDefaults);
    for (const problem of problems) messages.show(t('badValue', { problem }), { kind: 'notice' });
    const params = new URLSearchParams(search);
    for (const key of unknown) messages.show(t('notAnOption', { key, value: params.get(key) }), { kind: 'notice' });
    tools.acceptDrops(config.controls);
    viewer.controls.addEventListener('change', () => {
      state.camera = viewer.camera.position.toArray();
      control.updateUrl();
    });
    buildPanel();
    await Promise.all([control.applyKeys(Object.keys(rows)), shaders.lint()]);
    await shaders.settled();
  })();
  window.lab = lab;
  return lab;
}
