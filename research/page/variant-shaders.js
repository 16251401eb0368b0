// Shader text of the accuracy / speed variants (the bench README), derived from the lesson's own
// fragment shader so a variant differs from the lesson in exactly one respect. Pure string work,
// no DOM: Node tests import it directly. The student's text itself is never changed; these
// functions return new sources for a separate material (the variants build it).

// The page's given helpers (handout §3, "Nota adicional": IEC 61966-2-1), used by the Gouraud
// pair when a student's shader lacks them.
const EXACT_HELPERS = `vec3 to_sRGB(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  vec3 curve = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(curve, 12.92 * c, vec3(lessThanEqual(c, vec3(0.0031308))));
}

vec3 from_sRGB(vec3 encoded) {
  vec3 c = clamp(encoded, 0.0, 1.0);
  vec3 curve = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(curve, c / 12.92, vec3(lessThanEqual(c, vec3(0.04045))));
}`;

// The common approximation the handout warns about: a pure 2.2 power instead of the piecewise
// curve. It differs most in the darks, where sRGB is linear (slope 12.92) and x^(1/2.2) is not.
const GAMMA22_HELPERS = {
  to_sRGB: 'vec3 to_sRGB(vec3 linear) {\n  return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2));\n}',
  from_sRGB: 'vec3 from_sRGB(vec3 encoded) {\n  return pow(clamp(encoded, 0.0, 1.0), vec3(2.2));\n}',
};

// vec3 NAME(vec3 x) { ... } with a body that has no nested braces, as the given helpers are.
const helper = (name) => new RegExp(`vec3\\s+${name}\\s*\\(\\s*vec3\\s+\\w+\\s*\\)\\s*\\{[^{}]*\\}`);

/** The lesson's to_sRGB and from_sRGB definitions (or the given ones when it has none). */
export function srgbHelpers(fragment) {
  const found = ['to_sRGB', 'from_sRGB'].map((name) => helper(name).exec(fragment)?.[0]);
  return found.every(Boolean) ? found.join('\n\n') : EXACT_HELPERS;
}

/** The fragment shader with its sRGB helpers replaced by pow(x, 2.2) ones (srgb=gamma22). */
export function withGamma22(fragment) {
  let out = fragment;
  for (const [name, replacement] of Object.entries(GAMMA22_HELPERS)) {
    if (!helper(name).test(out)) {
      throw new Error(`variant-shaders: srgb=gamma22 needs the page's given ${name}() helper, which this shader does not define`);
    }
    out = out.replace(helper(name), replacement);
  }
  return out;
}

/**
 * Gouraud shading (shading=gouraud): the handout's Blinn-Phong sum evaluated per VERTEX, then
 * interpolated. The sum is linear in c_diff, so the vertex shader splits it into
 *   D = sum (1/r^2) I_light (n.l)   and   S = sum (1/r^2) (n.h)^m I_light (n.l)
 * and the fragment shader forms c_diff D + c_spec S with the texel of each fragment: the same
 * formula as the lesson, exact at the vertices; only the interpolation in between differs.
 * The encoding (to_sRGB) stays per fragment: it is display, not lighting.
 */
export function gouraudShaders(lessonFragment) {
  const vertexShader = `// Gouraud variant of the lesson (research/page/variant-shaders.js): lighting per vertex.
uniform vec3 lightPositions[NUM_LIGHTS];  // view space
uniform vec3 lightColors[NUM_LIGHTS];     // I_light, linear
uniform float roughness;                  // 1/m

varying vec3 vDiffuse;   // sum of (1/r^2) I_light (n.l)
varying vec3 vSpecular;  // sum of (1/r^2) (n.h)^m I_light (n.l)
varying vec2 vUv;

void main() {
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * viewPosition;
  vUv = uv;
  vec3 p = viewPosition.xyz;
  vec3 n = normalize(normalMatrix * normal);  // unit at the vertex: no interpolation yet
  vec3 v = normalize(-p);
  float m = 1.0 / roughness;
  vDiffuse = vec3(0.0);
  vSpecular = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; i++) {
    vec3 toLight = lightPositions[i] - p;
    float r2 = max(dot(toLight, toLight), 1e-12);
    vec3 l = toLight * inversesqrt(r2);
    vec3 halfway = l + v;
    float halfway2 = dot(halfway, halfway);
    vec3 h = halfway2 > 1e-12 ? halfway * inversesqrt(halfway2) : n;
    float nDotL = max(dot(n, l), 0.0);
    float nDotH = max(dot(n, h), 0.0);
    vec3 irradiance = lightColors[i] * nDotL / r2;
    vDiffuse += irradiance;
    vSpecular += pow(nDotH, m) * irradiance;
  }
}
`;
  const fragmentShader = `// Gouraud variant of the lesson (research/page/variant-shaders.js): per-vertex lighting, per-fragment texel.
uniform sampler2D diffuseTexture;
uniform float exposure;

varying vec3 vDiffuse;
varying vec3 vSpecular;
varying vec2 vUv;

${srgbHelpers(lessonFragment)}

void main() {
  vec3 cDiff = from_sRGB(texture2D(diffuseTexture, vUv).rgb);
  const vec3 cSpec = vec3(1.0);
  vec3 I = cDiff * vDiffuse + cSpec * vSpecular;
  gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);
}
`;
  return { vertexShader, fragmentShader };
}
