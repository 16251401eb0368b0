// "Inspect any variable": the handout's debugging advice ("Consideraciones adicionales:
// Debugging": show the values you doubt as colour) for the student's own variables. The page's
// shaders are parsed (lazily: the parser is loaded the first time the inspector is used), a copy
// captures the chosen variable (instrument(): of the fragment shader, or of the
// vertex shader with a fragment shader that draws what it carries), and the mesh wears that copy
// instead of the lesson material while a variable is chosen. The copy's compile errors are the
// inspector's: they never reach lab.shaderErrors. With no variable chosen nothing of this runs,
// so the lesson's picture is the same bytes as without the inspector.

import * as THREE from 'three';
import { analyse, instrument } from './instrument.js';
import { describeVariables } from './variables.js';
import { captureOf, scaleOf } from './choice.js';
import { createPasses } from './passes.js';
import { errorData } from './errors.js';
import { routeCopyErrors } from './copy-errors.js';
import { chosenOf, probeAnswer } from './answers.js';
import { inspectUniforms, setColouring } from './uniforms.js';

let parserLoad = null;
/** The parser, imported on first use (it is most of a megabyte: not on every page load). */
export const loadParser = () => (parserLoad ??= import('@shaderfrog/glsl-parser'));

/**
 * viewer, scene, shaders: the page's own (its viewer, scene and shader sources); state: the page
 * state; onChange(): called when the variable list, the choice, the survey or an error change.
 */
export function createInspector({ viewer, scene, shaders, state, onChange = () => {} }) {
  const { renderer } = viewer;
  const passes = createPasses({ viewer, mesh: scene.mesh });
  const own = inspectUniforms();
  const material = new THREE.ShaderMaterial({ side: THREE.FrontSide });
  let parser = null;
  let built = null; // { variable, point } of the copy the material holds
  let tried = null; // { vertex, fragment, version, key } of the last build, whether it worked or not
  let variables = { vertex: null, fragment: null, list: [] };
  let active = false;
  let error = null; // the build's: the parser, a variable not there, the copy's compile errors
  let colourError = null; // the colouring's: a component the variable does not have
  let errorWhy = null; // their data (js/inspector/errors.js), for the page's language
  let colourWhy = null;
  let survey = null;

  // A program holding the capture is the inspector's: its errors are shown here, not the lesson's.
  routeCopyErrors(renderer, (log) => {
    error = `inspector: the copy of your shader with the capture did not compile: ${log}`;
    errorWhy = { code: 'copyFailed', vars: { log } };
  });
  scene.setOverride(() => (active ? material : null));

  /** The variables of the shaders on the page now, the fragment shader's first (parsed once per text). */
  function listed() {
    const { vertex, fragment } = shaders.sources;
    if (variables.fragment !== fragment || variables.vertex !== vertex) {
      variables = { vertex, fragment, list: [] };
      // Each stage on its own: a vertex shader the parser cannot read leaves the fragment's list.
      for (const [stage, source] of [
        ['fragment', fragment],
        ['vertex', vertex],
      ]) {
        try {
          variables.list.push(...analyse(parser, source, stage).variables);
        } catch (e) {
          if (!error) [error, errorWhy] = [e.message, errorData(e)];
        }
      }
    }
    return variables.list;
  }

  const signature = () => ({
    vertex: shaders.sources.vertex,
    fragment: shaders.sources.fragment,
    version: scene.material.version,
    key: JSON.stringify(captureOf(state)),
  });

  function setActive(on) {
    if (active === on) return;
    active = on;
    scene.updateMaterial();
  }

  /** Builds the copy for the current state and sources, and compiles it; false if it cannot. */
  function rebuild() {
    tried = signature();
    const { vertex, fragment } = tried;
    built = null;
    error = null;
    errorWhy = null;
    listed();
    try {
      const made = instrument(parser, { vertex, fragment }, captureOf(state));
      // The lesson material's vertex shader is the page's through the plugins' wrappers.
      material.vertexShader = made.vertex ?? scene.material.vertexShader;
      material.fragmentShader = made.source;
      material.defines = { ...scene.material.defines };
      material.uniforms = { ...scene.material.uniforms, ...own };
      material.wireframe = state.wireframe;
      material.needsUpdate = true;
      built = { variable: made.variable, point: made.point };
      passes.trial(material);
    } catch (e) {
      error = e.message;
      errorWhy = errorData(e);
    }
    setActive(built !== null && error === null && !scene.failed);
    onChange();
    return built !== null;
  }

  // Each frame while a variable is shown: follow new sources (Reload, lab.setShaders, a new
  // number of lights), survey the view, and set the scale from it before the frame is drawn.
  viewer.onBeforeRender(() => {
    if (!state.inspect || !parser || scene.failed) return setActive(false);
    const now = signature();
    const stale = !tried || Object.keys(now).some((k) => now[k] !== tried[k]);
    if (stale) rebuild();
    if (!built || error) return setActive(false);
    try {
      setColouring(own, built.variable, state);
      colourError = null;
    } catch (e) {
      colourError = e.message;
      colourWhy = errorData(e);
      setActive(false);
      onChange();
      return undefined;
    }
    setActive(true);
    own.labInspectRange.value = 1;
    survey = passes.survey(material);
    own.labInspectRange.value = scaleOf(state.inspectRange, survey);
    onChange();
    return undefined;
  });

  let pending = null; // the keys of one lab.set are applied together: one build for them all

  return {
    /**
     * The handler of the inspect keys: loads the parser when a variable is chosen, builds the
     * copy; false when the chosen variable is not in the shader.
     */
    apply() {
      pending ??= Promise.resolve().then(async () => {
        pending = null;
        if (!state.inspect) {
          setActive(false);
          error = null;
          colourError = null;
          onChange();
          return true;
        }
        parser ??= await loadParser();
        const now = signature();
        if (tried && built && Object.keys(now).every((k) => now[k] === tried[k])) return true;
        return rebuild();
      });
      return pending;
    },
    /** The variables listed so far, without loading the parser ([] before it is loaded). */
    get list() {
      return parser ? describeVariables(listed()) : [];
    },
    /** The variables of the shader on the page (loads the parser). */
    async variables() {
      parser ??= await loadParser();
      return describeVariables(listed());
    },
    /** What is shown: { variables, chosen, error, scale, survey } (lab.inspect()'s answer). */
    async report() {
      const list = await this.variables();
      const chosen = active && built ? chosenOf(built, state) : null;
      return {
        variables: list,
        chosen,
        error: error ?? colourError,
        scale: active ? own.labInspectRange.value : null,
        survey: active ? survey : null,
      };
    },
    /**
     * The value at CSS pixel (x, y) of the canvas and the layer's inputs there (lab.probe); a
     * matrix's value is its columns, and `shown` the vector drawn (a column or the product).
     */
    probe(x, y) {
      const variable = active ? built.variable : null;
      const found = passes.probe(active ? material : null, x, y, variable?.columns ?? 0);
      return probeAnswer(variable, found, x, y);
    },
    get active() {
      return active;
    },
    get error() {
      return error ?? colourError;
    },
    /** The error shown, as { data: { code, vars } or null, text }, or null (the inspector's error words). */
    get errorInfo() {
      if (error) return { data: errorWhy, text: error };
      return colourError ? { data: colourWhy, text: colourError } : null;
    },
    get built() {
      return active ? built : null;
    },
    get survey() {
      return active ? survey : null;
    },
    /** R of the signed scale -R..R in use. */
    get scale() {
      return active ? own.labInspectRange.value : null;
    },
    /** The statements of the chosen variable where a capture can go (for the panel). */
    points: () => (built ? describeVariables([built.variable])[0].points : []),
    get loaded() {
      return parser !== null;
    },
  };
}
