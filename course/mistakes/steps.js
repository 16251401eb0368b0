// The lessons' structure, as the catalogue of mistakes sees it: each quantity or step a lesson
// computes, by the text of the solution page that computes it. A quantity shared by lessons is
// listed once with each page's text: normal mapping lights its surface as phong.html does
// (handout, section 5: the lighting "as in section 3"), so every step of the Blinn-Phong sum is on
// both pages and every mistake made on it is made on both (generatedMistakes).

/** The page prefix of an entry's id. */
export const PREFIX = { 'phong.html': 'phong', 'envMapping.html': 'env', 'normalMapping.html': 'normal' };

const LIT = ['phong.html', 'normalMapping.html'];
const both = (text) => Object.fromEntries(LIT.map((p) => [p, text]));

/** The Blinn-Phong sum of section 3, one line on both lit pages. */
export const SUM = 'I += (cDiff + cSpec * pow(nDotH, m)) * lightColors[i] * nDotL / r2;';
export const DECODE = 'vec3 cDiff = from_sRGB(texture2D(diffuseTexture, vUv).rgb);';
export const ENCODE = 'gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);';

/**
 * The vectors the handout wants of unit length: `text` computes the unit vector on a page,
 * `raw` is the same line without the normalisation.
 */
export const UNIT_VECTORS = [
  {
    slug: 'normal',
    name: { es: 'la normal', en: 'the normal' },
    pages: {
      'phong.html': {
        text: `vec3 n = normalLength2 > 1e-12 ? vNormal * inversesqrt(normalLength2)
                                 : normalize(cross(dFdx(vPosition), dFdy(vPosition)));`,
        raw: 'vec3 n = vNormal;',
      },
      'envMapping.html': {
        text: `vec3 n = normalLength2 > 1e-12 ? vNormal * inversesqrt(normalLength2)
                                 : normalize(cross(dFdx(vPosition), dFdy(vPosition)));`,
        raw: 'vec3 n = vNormal;',
      },
    },
  },
  {
    slug: 'mapped-normal',
    name: { es: 'la normal del mapa en espacio de la cámara', en: 'the mapped normal in view space' },
    pages: {
      'normalMapping.html': {
        text: 'vec3 n = nTangentLength2 > 1e-12 ? normalize(tangentToView * nTangent) : N;',
        raw: 'vec3 n = tangentToView * nTangent;',
      },
    },
  },
  {
    slug: 'geometric-normal',
    name: { es: 'la normal interpolada N', en: 'the interpolated normal N' },
    pages: {
      'normalMapping.html': { text: 'vec3 N = dot(vNormal, vNormal) > 1e-12 ? normalize(vNormal) : faceNormal;', raw: 'vec3 N = vNormal;' },
    },
  },
  {
    slug: 'tangent',
    name: { es: 'la tangente T', en: 'the tangent T' },
    pages: {
      'normalMapping.html': {
        text: 'vec3 T = dot(vTangent, vTangent) > 1e-12 ? normalize(vTangent) : normalize(dFdx(vPosition));',
        raw: 'vec3 T = vTangent;',
      },
    },
  },
  {
    slug: 'l',
    name: { es: 'l (hacia la luz)', en: 'l (to the light)' },
    pages: both({ text: 'vec3 l = toLight * inversesqrt(r2);', raw: 'vec3 l = toLight;' }),
  },
  {
    slug: 'v',
    name: { es: 'v (hacia la cámara)', en: 'v (to the camera)' },
    pages: {
      ...both({ text: 'vec3 v = normalize(-vPosition);', raw: 'vec3 v = -vPosition;' }),
      'envMapping.html': { text: 'vec3 v = normalize(vPosition);', raw: 'vec3 v = vPosition;' },
    },
  },
  {
    slug: 'h',
    name: { es: 'h (el vector medio)', en: 'h (the half vector)' },
    pages: both({ text: 'vec3 h = halfway2 > 1e-12 ? halfway * inversesqrt(halfway2) : n;', raw: 'vec3 h = halfway;' }),
  },
];

/**
 * The transforms of the vertex shaders: `text` on each page, and the same transform made in the
 * wrong space (`object`: no matrix), as a point (w = 1: translated), in the wrong order (the
 * vector on the left: the transpose) and with the wrong matrix (`other`).
 */
export const TRANSFORMS = [
  {
    slug: 'normal',
    name: { es: 'la normal', en: 'the normal' },
    matrix: 'normalMatrix',
    pages: Object.fromEntries(
      ['phong.html', 'envMapping.html', 'normalMapping.html'].map((p) => [
        p,
        {
          text: 'vNormal = normalMatrix * normal;',
          object: 'vNormal = normal;',
          point: 'vNormal = (modelViewMatrix * vec4(normal, 1.0)).xyz;',
          order: 'vNormal = normal * normalMatrix;',
        },
      ]),
    ),
  },
  {
    slug: 'tangent-frame',
    name: { es: 'la tangente y la bitangente', en: 'the tangent and bitangent' },
    matrix: 'mat3(modelViewMatrix)',
    pages: {
      'normalMapping.html': {
        text: ['vTangent = mat3(modelViewMatrix) * tangent;', 'vBitangent = mat3(modelViewMatrix) * bitangent;'],
        object: ['vTangent = tangent;', 'vBitangent = bitangent;'],
        point: ['vTangent = (modelViewMatrix * vec4(tangent, 1.0)).xyz;', 'vBitangent = (modelViewMatrix * vec4(bitangent, 1.0)).xyz;'],
        order: ['vTangent = tangent * mat3(modelViewMatrix);', 'vBitangent = bitangent * mat3(modelViewMatrix);'],
      },
    },
  },
  {
    slug: 'tangent-to-view',
    name: { es: 'la normal del mapa (tangente → cámara)', en: 'the mapped normal (tangent to view space)' },
    matrix: 'mat3(T, B, N)',
    pages: {
      'normalMapping.html': {
        text: 'normalize(tangentToView * nTangent)',
        order: 'normalize(nTangent * tangentToView)',
      },
    },
  },
];

/** The sRGB conversions: the texture's decoding and the output's encoding (handout, section 3). */
export const CONVERSIONS = {
  decode: both({
    text: DECODE,
    missed: 'vec3 cDiff = texture2D(diffuseTexture, vUv).rgb;',
    twice: 'vec3 cDiff = from_sRGB(from_sRGB(texture2D(diffuseTexture, vUv).rgb));',
  }),
  encode: both({
    text: ENCODE,
    missed: 'gl_FragColor = vec4(exposure * I, 1.0);',
    twice: 'gl_FragColor = vec4(to_sRGB(to_sRGB(exposure * I)), 1.0);',
  }),
};

export const LIT_PAGES = LIT;
