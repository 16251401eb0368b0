// The in-page half of opening a lesson page: wait for window.lab, optionally give it other
// shaders or another state, and collect what it reports (README "Test API"). One function for
// every caller: Node passes captureLab to page.evaluate (openPage, for the tests and the
// grader), the hand-in page's self-check calls it on an iframe's window. The kit builder
// ships whatever the hand-in page imports, so this module imports nothing; and captureLab
// refers to nothing outside its own body, because page.evaluate sends only the function's
// source to the page.

export const PNG_PREFIX = 'data:image/png;base64,';

/**
 * Whether captureLab's result says the page's shaders compiled and linked: no shader error, and
 * lab.setShaders (when it was asked to) did not answer false. Whether the page started at all is
 * `failure`'s to say.
 */
export const compiles = (capture) => capture.shaderErrors.length === 0 && capture.compiled !== false;

/**
 * captureLab(request, win = the page's global) -> {
 *   started, failure (text or null), errors, shaderErrors: [{ stage, line, message, hint }], warnings,
 *   png (data URL or null), compiled (what lab.setShaders said, else null), contextLost,
 *   renderer (the WebGL context's unmasked RENDERER string, or null),
 *   api: { reset, setShaders } }.
 * request: { waitMs: how long window.lab may take to appear (default 20000),
 *            shaders: { vertex, fragment, html, draw, lint } for lab.setShaders (html: the file they come
 *              from, which gives the lines of shaderErrors; draw, lint: its options), params: a scene's URL-style state
 *              for lab.reset (every other key back to the page's defaults; lab.set where the
 *              page has no reset), snapshot: false to skip the PNG, opaque: true for the PNG with
              every alpha read as 1 (lab.snapshot's option; the colour a shader writing alpha 0
              computed) }.
 * Never rejects for the page's trouble: it is reported in `failure`. The caller bounds the time.
 */
export async function captureLab(request = {}, win = globalThis) {
  const { waitMs = 20_000, shaders = null, params = null, snapshot = true, opaque = false } = request ?? {};
  const result = {
    started: false,
    failure: null,
    errors: [],
    shaderErrors: [],
    warnings: [],
    png: null,
    compiled: null,
    contextLost: false,
    renderer: null,
    api: { reset: false, setShaders: false },
  };
  const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
  const started = Date.now();
  const find = () => {
    try {
      return win.lab; // a frame that navigated elsewhere throws on access
    } catch {
      return undefined;
    }
  };
  let lab = find();
  while (!lab) {
    if (Date.now() - started > waitMs) {
      result.failure = 'the page never started (window.lab undefined)';
      return result;
    }
    await sleep(50);
    lab = find();
  }
  result.started = true;
  result.api = { reset: typeof lab.reset === 'function', setShaders: typeof lab.setShaders === 'function' };
  try {
    // Which rasteriser draws: the self-check's limits depend on it (the metric's limitsFor).
    const gl = lab.renderer?.getContext?.();
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    result.renderer = gl ? String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER)) : null;
  } catch {
    result.renderer = null;
  }
  const step = async (what, run) => {
    if (result.failure) return;
    try {
      await run();
    } catch (error) {
      result.failure = `${what}: ${String(error?.message ?? error).split('\n')[0]}`;
    }
  };
  // lab.ready rejects only when the page cannot render at all (no WebGL): that is the failure.
  await step('the page did not start', () => lab.ready);
  if (shaders) {
    await step('lab.setShaders', async () => {
      if (!result.api.setShaders) throw new Error('this page has no lab.setShaders; load the page with the shaders instead');
      // Older pages take only `html` and ignore the rest.
      const { html, draw, lint } = shaders;
      const compiled = await lab.setShaders({ vertex: shaders.vertex, fragment: shaders.fragment }, { html, draw, lint });
      if (typeof compiled === 'boolean') result.compiled = compiled;
    });
  }
  // The snapshot below draws the frame: reset need not draw one first (older pages ignore the option).
  const options = { draw: !snapshot };
  if (params)
    await step(result.api.reset ? 'lab.reset' : 'lab.set', () =>
      result.api.reset ? lab.reset(params, options) : lab.set(params, options),
    );
  const lost = () => {
    try {
      return lab.renderer?.getContext?.()?.isContextLost?.() === true;
    } catch {
      return false;
    }
  };
  result.contextLost = lost();
  if (snapshot && !result.failure && !result.contextLost) {
    await step('lab.snapshot', async () => {
      const png = await (opaque ? lab.snapshot({ opaque: true }) : lab.snapshot());
      if (typeof png !== 'string' || !png.startsWith('data:image/png;base64,')) throw new Error('did not return a PNG data URL');
      result.png = png;
    });
    // A context lost while drawing gives a blank image that looks like a render: never use it.
    result.contextLost = lost();
    if (result.contextLost) result.png = null;
    // The frame may have compiled a program (a scene's own variant of the lesson's): its errors
    // are reported once the page has the HTML text for their lines, a task later.
    await sleep(0);
  }
  // Read after the frame, which is where three.js compiles and reports.
  result.errors = Array.from(lab.errors ?? [], String);
  result.shaderErrors = Array.from(lab.shaderErrors ?? [], (e) => ({
    stage: String(e.stage),
    line: e.line === null || e.line === undefined ? null : Number(e.line),
    message: String(e.message),
    // The GLSL ES 1.00 habit behind the error, as data (the layer's habit hints word it): { id, name, use }.
    hint: e.hint ? { id: String(e.hint.id), name: String(e.hint.name ?? ''), use: String(e.hint.use ?? '') } : null,
  }));
  result.warnings = Array.from(lab.warnings ?? [], String);
  return result;
}

/**
 * One shader error ({ stage, line, message }) as text for a person: "fragment shader, line 57:
 * message", then the lines around it quoted from `text` (the HTML file the line counts in). A
 * link error (stage 'link', line null) belongs to no line: "link: message". `lineWord`: the
 * reader's word for "line" (the i18n table's `line`).
 */
export function describeShaderError({ stage, line, message }, text = '', { lineWord = 'line' } = {}) {
  if (line === null) return `${stage}: ${message}`;
  const lines = String(text).split('\n');
  const head = `${stage} shader, ${lineWord} ${line}: ${message}`;
  if (!(line >= 1 && line <= lines.length)) return head;
  const quoted = [];
  for (let n = Math.max(1, line - 1); n <= Math.min(lines.length, line + 1); n++) {
    quoted.push(`${n === line ? '>' : ' '} ${n} | ${lines[n - 1].replace(/\r$/, '')}`);
  }
  return `${head}\n${quoted.join('\n')}`;
}
