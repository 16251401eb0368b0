// The mistakes of the lit pages that are not one generated step (generatedMistakes): lighting done
// in world space moves several lines at once. Made on phong.html and normalMapping.html alike
// (handout, section 5: the lighting of section 3); normalMapping.html also moves its tangent frame.

const WORLD = [
  ['vPosition = viewPosition.xyz;', 'vPosition = (modelMatrix * vec4(position, 1.0)).xyz;'],
  ['vNormal = normalMatrix * normal;', 'vNormal = mat3(modelMatrix) * normal;'],
  ['vec3 v = normalize(-vPosition);', 'vec3 v = normalize(cameraPosition - vPosition);'],
];

const worldSpace = (page, extra = []) => ({
  id: `${page === 'phong.html' ? 'phong' : 'normal'}-world-space`,
  page,
  kind: 'space',
  name: { es: 'iluminación en espacio del mundo', en: 'lighting in world space' },
  what: {
    es: 'Posición y normal están en espacio del mundo, pero las luces llegan en espacio de la cámara: haz todos los cálculos en espacio de la cámara (modelViewMatrix, normalMatrix).',
    en: 'Position and normal are in world space while the lights arrive in view space: do every computation in view space (modelViewMatrix, normalMatrix).',
  },
  edits: [...WORLD, ...extra],
});

export const LIT_MISTAKES = [
  worldSpace('phong.html'),
  worldSpace('normalMapping.html', [
    ['vTangent = mat3(modelViewMatrix) * tangent;', 'vTangent = mat3(modelMatrix) * tangent;'],
    ['vBitangent = mat3(modelViewMatrix) * bitangent;', 'vBitangent = mat3(modelMatrix) * bitangent;'],
  ]),
];
