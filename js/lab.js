// startLab(): what a lesson page calls after its shaders. It builds the viewer, the material,
// the panel, applies the URL's state and exposes the test API as window.lab (README, "Test API").

import * as THREE from 'three';
import { PARAMS, parseParams, formatParams, validate, ACCURACY_KEYS, isDefault } from './params.js';
import { pickLanguage, translator } from './i18n.js';
import { createViewer } from './viewer.js';
import { createMaterial, createBackFaces, shaderSource, updateLights, LIGHTS } from './material.js';
import { withStrictMath } from '../research/page/strict-math.js';
import { captureShaderErrors, scriptTagLine } from './shader-errors.js';
import { lintShaders } from './shader-lint.js';
import { fetchShaderSources } from './shader-reload.js';
import { createMessages } from './messages.js';
import { createApplier } from './apply.js';
import { createEnvironmentBackground } from './environment.js';
import { createDebugViews, availableViews } from './debug-views.js';
import { createPanel } from './panel.js';
import { createFilePicker, acceptDrops } from './files.js';
import { downloadScreenshot, framingPosition, bindKeys, createLegend } from './page-tools.js';

// Keys in the order they are applied (the mesh before its helpers).
const ORDER = ['strictMath', 'lights', 'mesh', 'sphereSegments', 'texture', 'normalMap', 'envMap', 'showEnvironment', 'axes', 'wireframe',
  'debugView', 'normals', 'showTangents', 'normalLength', 'fixLights', 'exposure', 'roughness', 'bumpiness', 'camera',
  'shading', 'precision', 'srgb', 'mipmaps', 'errorView', 'stats'];
// Drawn instead of the lesson while its shaders do not compile.
const WARNING_COLOR = 0xff5a1e;

/**
 * config: { lesson: 'phong' | …, uniforms: [names], controls: [state keys], defaults: {state}, tangents: bool,
 *           vertexShader = 'vertexShader', fragmentShader = 'fragmentShader' (script ids) }
 */
export function startLab(config) {
  const { state, problems } = parseParams(location.search, config.defaults);
  const lang = pickLanguage(state.lang, navigator.languages ?? []);
  const t = translator(lang);
  document.documentElement.lang = lang;
  document.body.classList.toggle('lab-no-ui', !state.ui);
  const pageName = location.pathname.split('/').pop().replace(/\.html?$/, '') || 'lab';

  const viewer = createViewer(document.body, { size: state.size });
  const messages = createMessages(document.body, { dismissLabel: t('dismiss') });
  for (const problem of problems) messages.show(problem, { kind: 'notice' });

  const ids = { vertex: config.vertexShader ?? 'vertexShader', fragment: config.fragmentShader ?? 'fragmentShader' };
  const sources = { vertex: shaderSource(ids.vertex), fragment: shaderSource(ids.fragment) };
  const material = createMaterial({ vertexShader: sources.vertex, fragmentShader: sources.fragment, uniforms: config.uniforms });
  const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
  viewer.scene.add(mesh);
  const syncBackFaces = createBackFaces(mesh);
  viewer.onBeforeRender(() => syncBackFaces(viewer.camera));
  viewer.onBeforeRender(() => updateLights(material.uniforms, viewer.camera, state.fixLights, state.lights ?? LIGHTS));

  const environment = material.uniforms.environmentMap ? createEnvironmentBackground(viewer.camera) : null;
  if (environment) viewer.scene.add(environment.object);
  const lights = Boolean(material.uniforms.lightPositions);
  const debugViewNames = availableViews({ tangents: Boolean(config.tangents), lights });
  const ctx = {
    viewer, mesh, material, messages, t, state, config, environment, meshInfo: null,
    shaderFailed: false,
    warningMaterial: new THREE.MeshBasicMaterial({
      color: new THREE.Color().setHex(WARNING_COLOR, THREE.LinearSRGBColorSpace), // these bytes on screen
      side: THREE.DoubleSide,
    }),
    debugViews: createDebugViews({ lightPositions: material.uniforms.lightPositions ?? { value: [] } }),
    showLegend: createLegend(document.body, t),
  };
  const { apply: applyKey, updateMaterial } = createApplier(ctx);

  // Issue 5's accuracy / speed variants (research/page/variants.js, with the error view and the stats
  // readout): imported only once a key leaves its default, so the lessons as written load none.
  Object.assign(ctx, { sources, updateMaterial, variantMaterial: null });
  let variants = null;
  ctx.applyVariant = (key) => {
    if (!variants && isDefault(key, state[key])) return true;
    variants ??= import('../research/page/variants.js').then((m) => m.createVariants(ctx));
    return variants.then((v) => v.apply(key));
  };
  ctx.generatedMesh = () => (state.mesh === 'sphere' && state.sphereSegments > 0
    ? import('../research/page/variants.js').then((m) => m.sphereMesh(state.sphereSegments, { tangents: Boolean(config.tangents) }))
    : null);

  /** Gives the material the current sources, with the strict-math prelude when asked for. */
  ctx.compileShaders = () => {
    const wrap = state.strictMath ? withStrictMath : (s) => s;
    material.vertexShader = wrap(sources.vertex);
    material.fragmentShader = wrap(sources.fragment);
    material.needsUpdate = true;
  };

  const shaderErrors = []; // { stage, line (in the HTML file), message }: lab.shaderErrors
  const pageHtml = () => fetch(location.href, { cache: 'no-store' }).then((r) => r.text()).catch(() => '');
  const errorCapture = captureShaderErrors(viewer.renderer, {
    sources,
    ids,
    lineWord: t('line'),
    html: pageHtml,
    report: (stage, text, entries = []) => {
      shaderErrors.push(...entries.map((e) => ({ stage, line: e.htmlLine, message: e.message })));
      messages.show(t('shaderError', { stage, file: `${pageName}.html` }), { kind: 'error', detail: text, group: 'shader' });
      ctx.shaderFailed = true;
      updateMaterial();
      viewer.requestRender();
    },
  });

  const warnings = [];
  /** Shows the lint warnings of the current sources, at their HTML lines, in a quieter style. */
  async function lint() {
    const html = await pageHtml();
    warnings.length = 0;
    for (const w of lintShaders(sources)) {
      const tagLine = scriptTagLine(html, ids[w.stage]);
      const text = t(`warn_${w.code}`, { ...w, file: `${pageName}.html`, line: tagLine ? tagLine + w.line - 1 : w.line });
      warnings.push(text);
      messages.show(text, { kind: 'warning', group: 'shader' });
    }
  }

  const fromFile = new Set(); // keys holding a student's file: not expressible in the URL
  let urlTimer = null;
  function updateUrl() {
    clearTimeout(urlTimer);
    urlTimer = setTimeout(() => {
      const shown = Object.fromEntries(Object.entries(state).filter(([k]) => !fromFile.has(k)));
      const query = formatParams(shown, config.defaults);
      history.replaceState(null, '', query ? `?${query}` : location.pathname);
    }, 100);
  }

  /** Applies several keys (in a fixed order), then draws; settles after the frame. */
  async function apply(keys) {
    await Promise.all(ORDER.filter((k) => keys.includes(k)).map((k) => applyKey(k)));
    panel?.refresh();
    updateUrl();
    return viewer.requestRender();
  }

  async function loadFile(slot, file) {
    if (!slot) {
      messages.show(t('badDrop', { file: file.name }), { kind: 'error' });
      return;
    }
    if (await applyKey(slot, file)) fromFile.add(slot);
    panel?.refresh();
    updateUrl();
    await viewer.requestRender();
  }

  /** Re-reads the page's file, recompiles, and keeps everything else as it is. */
  async function reloadShaders() {
    let fresh;
    try {
      fresh = await fetchShaderSources(location.href, ids);
    } catch (error) {
      messages.show(t('reloadFailed', { reason: error.message }), { kind: 'error' });
      return;
    }
    messages.clear('shader');
    shaderErrors.length = 0;
    Object.assign(sources, fresh);
    ctx.compileShaders();
    ctx.shaderFailed = false;
    updateMaterial();
    await viewer.requestRender();
    await Promise.all([errorCapture.settled(), lint()]);
    if (!ctx.shaderFailed) messages.show(t('shadersReloaded'), { kind: 'notice', group: 'shader' });
    await viewer.requestRender();
  }

  const actions = {
    reloadShaders,
    screenshot: () => downloadScreenshot(viewer, pageName),
    // The hand-in page (course/handin/index.html) checks the pages and builds the zip.
    handin: () => window.open('course/handin/index.html', '_blank'),
    frameMesh: () => {
      const radius = mesh.geometry.boundingSphere?.radius ?? 1;
      state.camera = framingPosition(viewer.camera, radius);
      return apply(['camera']);
    },
  };
  bindKeys(actions);
  const pickFile = createFilePicker(loadFile);
  acceptDrops(document.body, config.controls.filter((k) => ['mesh', 'texture', 'normalMap'].includes(k)), loadFile);

  const panel = state.ui
    ? createPanel({
      state,
      controls: [...config.controls, ...(ACCURACY_KEYS[config.lesson] ?? [])],
      t,
      actions,
      debugViews: debugViewNames,
      onChange: (key) => {
        fromFile.delete(key);
        apply([key]);
      },
      onLoad: pickFile,
    })
    : null;

  viewer.controls.addEventListener('change', () => {
    state.camera = viewer.camera.position.toArray();
    updateUrl();
  });

  const lab = {
    ready: Promise.all([apply(ORDER), lint()]).then(() => errorCapture.settled()),
    errors: messages.errors,
    warnings,
    shaderErrors,
    /** Same keys and values as the URL (strings or parsed values); settles after the frame. */
    set(params) {
      for (const [key, raw] of Object.entries(params)) {
        if (!PARAMS[key]) throw new Error(`lab.set: unknown key '${key}' (known: ${Object.keys(PARAMS).join(', ')})`);
        state[key] = validate(key, typeof raw === 'string' ? PARAMS[key].parse(raw) : raw);
        fromFile.delete(key);
      }
      return apply(Object.keys(params));
    },
    render: () => viewer.requestRender(),
    snapshot: async () => viewer.snapshot(),
    loadFile,
    reloadShaders,
    debugViews: debugViewNames,
    lesson: config.lesson,
    /** Float render of the mesh's geometry (research/page/geometry-pass.js), loaded only when asked for. */
    geometryPass: (options) => import('../research/page/geometry-pass.js').then((m) => m.geometryPass(lab, options)),
    get state() {
      return structuredClone(state);
    },
    get meshInfo() {
      return ctx.meshInfo;
    },
    get frames() {
      return viewer.frames;
    },
    uniforms: material.uniforms,
    renderer: viewer.renderer,
    scene: viewer.scene,
    camera: viewer.camera,
    controls: viewer.controls,
    mesh,
    material,
    THREE,
  };
  window.lab = lab;
  return lab;
}
