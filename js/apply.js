// Applies one state key to the scene: the single place where a URL parameter, a panel control,
// a dropped file or lab.set() turns into a change of mesh, texture, uniform or helper.

import { VertexNormalsHelper } from 'three/addons/helpers/VertexNormalsHelper.js';
import { VertexTangentsHelper } from 'three/addons/helpers/VertexTangentsHelper.js';
import { uniformValue } from './params.js';
import { LIGHTS, setLightCount } from './material.js';
import { loadMesh, loadTexture, loadCubeMap, meshUrl, defaultDiffuse, flatNormalMap } from './assets.js';

// State key → the uniform that receives the texture, and what stands in for "none".
const TEXTURE_SLOTS = {
  texture: { uniform: 'diffuseTexture', none: defaultDiffuse, load: loadTexture, error: 'badImage' },
  normalMap: { uniform: 'normalMap', none: flatNormalMap, load: loadTexture, error: 'badImage' },
  envMap: { uniform: 'environmentMap', none: null, load: loadCubeMap, error: 'badCube' },
};
// Line helpers: state key → what draws them and the attribute they need.
const HELPERS = {
  normals: { make: (mesh, size) => new VertexNormalsHelper(mesh, size, 0xffff00), attribute: 'normal' },
  showTangents: { make: (mesh, size) => new VertexTangentsHelper(mesh, size, 0x00ffff), attribute: 'tangent' },
};

/**
 * Creates the applier for one page. `ctx` holds the viewer, the mesh, the material, the
 * messages, the translator, the state and the page config. Returns apply(key, source), where
 * source is a File for a student's file, or undefined to use state[key]. Resolves to true if
 * the change took, false if it was refused (and the state was restored).
 */
export function createApplier(ctx) {
  const { viewer, mesh, material, messages, t, state, config } = ctx;
  const latest = {}; // key → token of the newest load, so a slow old load cannot win a race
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
  }

  /**
   * The material on the mesh: a debug view, the warning colour after a shader error, an accuracy
   * variant of the lesson (research/page/variants.js), or the lesson's.
   */
  function updateMaterial() {
    mesh.material = ctx.debugViews?.(state.debugView) ?? (ctx.shaderFailed ? ctx.warningMaterial : ctx.variantMaterial ?? material);
    mesh.material.wireframe = state.wireframe;
    ctx.showLegend?.(state.debugView);
  }

  // What is loading: the URL, plus the tessellation when the sphere is generated (sphereSegments).
  const meshLabel = () => `${meshUrl(state.mesh)}${state.mesh === 'sphere' && state.sphereSegments ? `#${state.sphereSegments}` : ''}`;

  async function setMesh(source, previous) {
    const label = source ?? meshLabel();
    const loading = messages.show(t('loading', { file: source?.name ?? state.mesh }), { kind: 'info' });
    try {
      const { geometry, info } = (!source && (await ctx.generatedMesh?.())) ||
        (await loadMesh(source ?? meshUrl(state.mesh), { tangents: config.tangents }));
      if (latest.mesh !== label) return false;
      mesh.geometry.dispose();
      mesh.geometry = geometry;
      updateHelpers();
      ctx.meshInfo = info;
      messages.show(t('meshInfo', { file: info.name, vertices: info.vertices, triangles: info.triangles }), { kind: 'notice' });
      if (info.generatedUVs) messages.show(t('generatedUVs', { file: info.name }), { kind: 'info' });
      if (info.generatedNormals) messages.show(t('generatedNormals', { file: info.name }), { kind: 'info' });
      return true;
    } catch (error) {
      const file = source?.name ?? state.mesh;
      messages.show(t('badObj', { file, reason: error.message }), { kind: 'error' });
      state.mesh = previous;
      return false;
    } finally {
      loading.remove();
    }
  }

  async function setTexture(key, source, previous) {
    const slot = TEXTURE_SLOTS[key];
    const uniform = material.uniforms[slot.uniform];
    if (!uniform) return false;
    const value = state[key];
    const label = source ?? value;
    const loading = messages.show(t('loading', { file: source?.name ?? value }), { kind: 'info' });
    try {
      const texture = source || value !== 'none' ? await slot.load(source ?? value) : slot.none?.() ?? null;
      if (latest[key] !== label) return false;
      uniform.value?.dispose();
      uniform.value = texture;
      if (key === 'envMap') ctx.environment?.update(texture, state.showEnvironment);
      return true;
    } catch (error) {
      messages.show(t(slot.error, { file: source?.name ?? value }), { kind: 'error' });
      state[key] = previous;
      return false;
    } finally {
      loading.remove();
    }
  }

  async function apply(key, source, previous = state[key]) {
    if (source) state[key] = source.name;
    switch (key) {
      case 'mesh':
        latest.mesh = source ?? meshLabel();
        return setMesh(source, previous);
      case 'sphereSegments':
        // The bundled sphere at another tessellation (research/page/variants.js), through the mesh pipeline;
        // nothing to do for another mesh, or when 'mesh' is already loading this one.
        if (state.mesh !== 'sphere' || latest.mesh === meshLabel()) return true;
        latest.mesh = meshLabel();
        return setMesh(undefined, state.mesh);
      case 'shading':
      case 'precision':
      case 'srgb':
      case 'mipmaps':
      case 'errorView':
      case 'stats':
        // Accuracy / speed variants (issue 5): research/page/variants.js, loaded once one leaves its default.
        return ctx.applyVariant?.(key) ?? true;
      case 'texture':
      case 'normalMap':
      case 'envMap':
        latest[key] = source ?? state[key];
        return setTexture(key, source, previous);
      case 'showEnvironment':
        ctx.environment?.update(material.uniforms.environmentMap?.value ?? null, state.showEnvironment);
        return true;
      case 'axes':
        viewer.axes.visible = state.axes;
        return true;
      case 'wireframe':
        material.wireframe = state.wireframe;
        updateMaterial();
        return true;
      case 'debugView':
        updateMaterial();
        return true;
      case 'normals':
      case 'showTangents':
      case 'normalLength':
        updateHelpers();
        return true;
      case 'exposure':
      case 'roughness':
      case 'bumpiness':
        if (material.uniforms[key]) material.uniforms[key].value = uniformValue(key, state[key]);
        return true;
      case 'lights':
        setLightCount(material, (state.lights ?? LIGHTS).length);
        ctx.onLightsChanged?.();
        return true;
      case 'strictMath':
        ctx.compileShaders?.();
        return true;
      case 'camera':
        viewer.setCamera(state.camera);
        return true;
      default:
        // fixLights is read every frame; size, ui and lang only at start.
        return true;
    }
  }

  return { apply, updateMaterial };
}
