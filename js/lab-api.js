// window.lab, the test API (README, "Test API"): what the grader, the hand-in page, the
// benchmarks and the tests drive a page through. It only grows: members are added, never
// renamed or removed.

import * as THREE from 'three';

/**
 * config: the page's startLab config; viewer, scene, shaders, control, messages: the page's
 * parts (viewer, scene, shaders, state control, messages); state: the
 * page state; loadFile(slot, file): the page tools'; inspector: createInspector's.
 */
export function createLabApi({ config, viewer, scene, shaders, control, messages, state, loadFile, inspector }) {
  return {
    /** Assets loaded and on the GPU, shaders compiled, first frame drawn (settles even when a shader fails). */
    ready: null,
    errors: messages.errors,
    shaderErrors: shaders.errors,
    warnings: shaders.warnings,
    /**
     * Same keys and values as the URL (strings or parsed values); settles after the frame, or,
     * with { draw: false }, once applied (for a snapshot() right after, which draws).
     */
    set: (params, options) => control.set(params, options),
    /** Every key back to the page's defaults, then `params`; settles as set() does. */
    reset: (params, options) => control.reset(params, options),
    render: () => viewer.requestRender(),
    /** A PNG data URL of a frame drawn now; { opaque: true }: with every alpha read as 1 (a page writing alpha 0 still shows its colour). */
    snapshot: async (options) => viewer.snapshot(options),
    loadFile,
    reloadShaders: () => shaders.reload(),
    /**
     * Replaces the shaders with another file's ({ vertex, fragment } text), recompiles and
     * draws; `html`, that file's text, gives the lines of shaderErrors; `draw: false` draws only
     * the frame that compiles them (a snapshot comes next), `lint: false` leaves `warnings`
     * empty. Resolves to whether they compiled.
     */
    setShaders: (sources, options) => shaders.set(sources, options),
    /**
     * The inspector (README, "Inspector"): with no argument, a Promise of { variables, chosen,
     * error, scale, survey }; with a variable id or name, or { variable, at, iteration, as, range,
     * column, vector } (a matrix's column, or -1 and the vector it is applied to, [x, y, z] or '0,0,1'),
     * chooses it (as lab.set of the inspect keys; '' or null: none) and settles after the frame.
     */
    async inspect(spec) {
      if (spec !== undefined) await control.set(inspectParams(spec));
      return inspector.report();
    },
    /** The chosen variable's value at CSS pixel (x, y) of the canvas and the layer's inputs there. */
    probe: async (x, y) => inspector.probe(x, y),
    get debugViews() {
      return scene.debugViews;
    },
    lesson: config.lesson,
    get state() {
      return structuredClone(state);
    },
    get meshInfo() {
      return scene.meshInfo;
    },
    get frames() {
      return viewer.frames;
    },
    uniforms: scene.material.uniforms,
    renderer: viewer.renderer,
    scene: viewer.scene,
    camera: viewer.camera,
    controls: viewer.controls,
    mesh: scene.mesh,
    material: scene.material,
    THREE,
  };
}

/** lab.inspect's argument as the inspect keys (a name alone: its last statement, every iteration). */
function inspectParams(spec) {
  if (spec === null || typeof spec === 'string') return { inspect: spec ?? '', inspectAt: 0, inspectIteration: -1 };
  const { variable = '', at = 0, iteration = -1, as = 'auto', range = 'auto', column = 0, vector = '0,0,1' } = spec;
  return {
    inspect: variable,
    inspectAt: at,
    inspectIteration: iteration,
    inspectAs: as,
    inspectColumn: column,
    inspectVector: Array.isArray(vector) ? vector.join(',') : String(vector),
    inspectRange: String(range),
  };
}

/**
 * window.lab of a page whose WebGL 2 context could not be created: it exists, says why in
 * `errors`, and `ready` rejects with that reason, so a tool waiting on it learns at once.
 */
export function labWithoutWebGL(config, reason) {
  const ready = Promise.reject(new Error(reason));
  ready.catch(() => {}); // a page nobody waits on logs no unhandled rejection
  return { ready, errors: [reason], shaderErrors: [], warnings: [], webgl: false, lesson: config.lesson };
}
