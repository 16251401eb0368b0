// Cost probes: the lesson's fragment
// shader with one piece taken out, so the difference in frame time to the lesson row is what
// that piece costs. They are measuring tools, not correct shaders: most change the picture.
// Proposals (PROPOSALS, beside these) are the rewrites that keep the handout's formula.
// Pure string work: runs in Node and in the page.

const replaceAll = (pattern, replacement) => (source) => {
  if (!pattern.test(source)) return null;
  return source.replace(new RegExp(pattern.source, 'g'), replacement);
};

// A helper's body -> a plain clamp (the transfer curve removed, the call kept).
const noCurve = (name) => (source) => {
  const re = new RegExp(`(vec3\\s+${name}\\s*\\(\\s*vec3\\s+(\\w+)\\s*\\)\\s*)\\{[^{}]*\\}`);
  return re.test(source) ? source.replace(re, (_, head, arg) => `${head}{ return clamp(${arg}, 0.0, 1.0); }`) : null;
};
// Steps applied in turn (one that does not apply is skipped); null if none applied.
const chain =
  (...steps) =>
  (source) => {
    const out = steps.reduce((s, step) => step(s) ?? s, source);
    return out === source ? null : out;
  };

/**
 * id -> { label, fragment(source) -> source | null (not applicable), defines? }.
 * Derivative probes replace dFdx/dFdy of the position by constants: the fallback normal then
 * folds to a constant, which removes the derivatives, the cross product and the normalize.
 */
export const PROBES = {
  'no-dfdx': {
    label: 'probe: no dFdx/dFdy fallback normal',
    fragment: chain(replaceAll(/dFdx\(vPosition\)/, 'vec3(1.0, 0.0, 0.0)'), replaceAll(/dFdy\(vPosition\)/, 'vec3(0.0, 1.0, 0.0)')),
  },
  'no-srgb': {
    label: 'probe: no sRGB curves (to_sRGB/from_sRGB = clamp)',
    fragment: chain(noCurve('to_sRGB'), noCurve('from_sRGB')),
  },
  'no-diffuse-fetch': {
    label: 'probe: no diffuse texture fetch (constant texel)',
    fragment: replaceAll(/texture2D\(diffuseTexture, vUv\)/, 'vec4(0.8, 0.8, 0.8, 1.0)'),
  },
  'no-normal-fetch': {
    label: 'probe: no normal-map fetch (flat texel)',
    fragment: replaceAll(/texture2D\(normalMap, vUv\)/, 'vec4(0.5, 0.5, 1.0, 1.0)'),
  },
  'no-cube-fetch': {
    label: 'probe: no cube-map fetch (colour from r)',
    fragment: replaceAll(/textureCube\(environmentMap, ([^;]*)\)\.rgb/, '(0.5 + 0.5 * $1)'),
  },
  'no-pow': {
    label: 'probe: no specular pow ((n.h)^m -> n.h)',
    fragment: replaceAll(/pow\(nDotH, m\)/, 'nDotH'),
  },
  'one-light': {
    label: 'probe: one light instead of two (NUM_LIGHTS = 1)',
    fragment: (s) => (/NUM_LIGHTS/.test(s) ? s : null),
    defines: { NUM_LIGHTS: 1 },
  },
};

/** The probes that apply to a fragment shader (the others would change nothing). */
export const probesFor = (fragment) => Object.keys(PROBES).filter((id) => PROBES[id].fragment(fragment) !== null);
