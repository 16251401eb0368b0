// The page state that URL parameters, the panel and `lab.set()` share (README, "Test API").
// Pure: no DOM, so Node tests import it directly.
//
// Slider values are kept in slider units (log2 where the slider is log2), exactly as the URL
// carries them; `uniformValue()` turns them into what the shader receives.

const bool = { parse: (s) => s === '1' || s === 'true', format: (v) => (v ? '1' : '0') };
const text = { parse: (s) => s, format: (v) => v };
const number = { parse: Number, format: (v) => String(Number(v.toPrecision(6))) };
const vector = {
  parse: (s) => s.split(',').map(Number),
  format: (v) => v.map((x) => Number(x.toFixed(4))).join(','),
};
// lights=x,y,z,r,g,b;x,y,z,r,g,b — world positions and linear colours (extends the API for the
// accuracy sweeps: a light on the surface, inside the mesh). null: the course's two lights.
const lightList = {
  parse: (s) =>
    s.split(';').map((light) => {
      const n = light.split(',').map(Number);
      if (n.length !== 6 || !n.every(Number.isFinite)) throw new Error('params: lights must be x,y,z,r,g,b groups separated by ;');
      return { position: n.slice(0, 3), color: n.slice(3) };
    }),
  format: (v) => v.map((l) => [...l.position, ...l.color].join(',')).join(';'),
};
const size = {
  parse: (s) => {
    const m = /^(\d+)x(\d+)$/.exec(s);
    if (!m) throw new Error('params: size must be WIDTHxHEIGHT in pixels, e.g. 512x512');
    return [Number(m[1]), Number(m[2])];
  },
  format: (v) => v.join('x'),
};
// One of a few named values (the accuracy / speed variants of issue 5, research/page/variants.js).
const choice = (values) => ({ ...text, values });
const numberChoice = (values) => ({ parse: Number, format: (v) => String(v), values });

// min/max bound the sliders; `log2: true` means the uniform is 2^value (handout, section 2:
// exposure; section 3 footnote 3: roughness holds 1/m; section 5: bumpiness).
export const PARAMS = {
  mesh: { ...text, default: 'sphere' },
  texture: { ...text, default: 'none' },
  normalMap: { ...text, default: 'none' },
  envMap: { ...text, default: 'none' },
  axes: { ...bool, default: true },
  wireframe: { ...bool, default: false },
  normals: { ...bool, default: false },
  showEnvironment: { ...bool, default: false },
  showTangents: { ...bool, default: false },
  debugView: { ...text, default: 'none' },
  fixLights: { ...bool, default: false },
  normalLength: { ...number, default: 0.3, min: 0.02, max: 0.5 },
  exposure: { ...number, default: 14, min: 10, max: 18, log2: true },
  roughness: { ...number, default: -8, min: -16, max: 0, log2: true },
  bumpiness: { ...number, default: 0, min: -4, max: 4, log2: true },
  camera: { ...vector, default: [0, 0, 5], length: 3 },
  size: { ...size, default: null },
  ui: { ...bool, default: true },
  strictMath: { ...bool, default: false },
  lights: { ...lightList, default: null },
  lang: { ...text, default: '' },
  // Accuracy / speed variants (issue 5; research/page/variants.js, research/page/error-view.js, research/page/stats.js). The
  // defaults are the lessons as written: per-fragment, highp, exact sRGB, the bundled sphere,
  // mipmapped textures, no error view, no stats readout.
  shading: { ...choice(['fragment', 'gouraud']), default: 'fragment' },
  precision: { ...choice(['highp', 'mediump']), default: 'highp' },
  srgb: { ...choice(['exact', 'gamma22']), default: 'exact' },
  sphereSegments: { ...numberChoice([0, 16, 64, 256]), default: 0 },
  mipmaps: { ...bool, default: true },
  errorView: { ...bool, default: false },
  stats: { ...bool, default: false },
};

// The variant keys each lesson offers in its "Accuracy / speed" panel folder. Gouraud and the
// sphere's tessellation only mean something for phong; the error view compares against the
// per-fragment highp shading, so only the two lit lessons have it.
export const ACCURACY_KEYS = {
  phong: ['shading', 'precision', 'srgb', 'sphereSegments', 'mipmaps', 'errorView', 'stats'],
  normalMapping: ['precision', 'srgb', 'mipmaps', 'errorView', 'stats'],
  envMapping: ['mipmaps', 'stats'],
  simpleTexture: ['stats'],
};

/** Whether a variant key holds its default (the lesson as written). */
export const isDefault = (key, value) => PARAMS[key].format(value) === PARAMS[key].format(PARAMS[key].default);

/** Value the shader receives for a slider held in slider units. */
export function uniformValue(key, value) {
  return PARAMS[key].log2 ? 2 ** value : value;
}

/** Checks one value; returns it (clamped to the slider range) or throws naming the key. */
export function validate(key, value) {
  const spec = PARAMS[key];
  if (!spec) throw new Error(`params: unknown parameter '${key}' (known: ${Object.keys(PARAMS).join(', ')})`);
  if (spec.min !== undefined) {
    if (!Number.isFinite(value)) throw new Error(`params: ${key} must be a number, got '${value}'`);
    return Math.min(spec.max, Math.max(spec.min, value));
  }
  if (spec.values && !spec.values.includes(value)) {
    throw new Error(`params: ${key} must be one of ${spec.values.join(', ')}, got '${value}'`);
  }
  if (spec.length && !(Array.isArray(value) && value.length === spec.length && value.every(Number.isFinite))) {
    throw new Error(`params: ${key} must be ${spec.length} numbers separated by commas, e.g. 0,0,5`);
  }
  if (key === 'lights' && value !== null && !(Array.isArray(value) && value.length > 0 && value.every((l) =>
    [l.position, l.color].every((v) => Array.isArray(v) && v.length === 3 && v.every(Number.isFinite))))) {
    throw new Error('params: lights must be a non-empty list of { position: [x, y, z], color: [r, g, b] }');
  }
  if (key === 'size' && value !== null && !(Array.isArray(value) && value.every((n) => n > 0 && n <= 8192))) {
    throw new Error(`params: size must be WIDTHxHEIGHT in pixels, e.g. 512x512`);
  }
  return value;
}

/**
 * Reads a query string into a state object: defaults, then the page's own defaults, then the URL.
 * Unknown keys and bad values are reported in `problems` rather than thrown, so a mistyped
 * address still opens the page.
 */
export function parseParams(search, pageDefaults = {}) {
  const state = {};
  for (const [key, spec] of Object.entries(PARAMS)) state[key] = spec.default;
  Object.assign(state, pageDefaults);
  const problems = [];
  for (const [key, raw] of new URLSearchParams(search)) {
    if (!PARAMS[key]) {
      problems.push(`params: unknown parameter '${key}' ignored`);
      continue;
    }
    try {
      state[key] = validate(key, PARAMS[key].parse(raw));
    } catch (error) {
      problems.push(`${error.message}; '${raw}' ignored`);
    }
  }
  return { state, problems };
}

/** Query string holding the keys whose values differ from the page's defaults. */
export function formatParams(state, pageDefaults = {}) {
  const query = new URLSearchParams();
  for (const [key, spec] of Object.entries(PARAMS)) {
    if (!(key in state)) continue;
    const base = key in pageDefaults ? pageDefaults[key] : spec.default;
    const value = state[key];
    if (value === null || value === undefined) continue;
    if (spec.format(value) !== (base === null ? null : spec.format(base))) query.set(key, spec.format(value));
  }
  return query.toString();
}
