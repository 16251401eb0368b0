// The mistakes students make in normalMapping.html (handout, section 5: the normal read from a
// DirectX-style tangent-space map, x and y scaled by bumpiness, brought to view space by the
// T, B, N frame, then the Blinn-Phong sum of section 3), as edits of the solution's shader text: those of its own
// steps; the lighting's and the transforms' are generated (generatedMistakes).
// `catches`: as in the catalogue.

export const NORMAL_MAPPING_MISTAKES = [
  {
    id: 'normal-no-green-flip',
    page: 'normalMapping.html',
    kind: 'sign',
    catches: ['bumpiness-max'],
    name: { es: 'verde sin invertir', en: 'green not flipped' },
    what: {
      es: 'El mapa de normales sigue el convenio de DirectX (el verde apunta hacia abajo): cambia el signo de la componente y tras leerla.',
      en: 'The normal map follows the DirectX convention (green points down): negate the y component after reading it.',
    },
    edits: [['nTangent.y = -nTangent.y;', '']],
  },
  {
    id: 'normal-bumpiness-ignored',
    page: 'normalMapping.html',
    kind: 'factor',
    catches: ['bumpiness-max'],
    name: { es: 'bumpiness sin usar', en: 'bumpiness ignored' },
    what: {
      es: 'El slider bumpiness no cambia nada: multiplica por bumpiness las componentes x e y de la normal del mapa (no la z) antes de normalizar.',
      en: "The bumpiness slider changes nothing: multiply the map normal's x and y (not z) by bumpiness before normalising.",
    },
    edits: [['nTangent.xy *= bumpiness;', '']],
  },
  {
    id: 'normal-bumpiness-on-z',
    page: 'normalMapping.html',
    kind: 'factor',
    catches: ['bumpiness-max'],
    name: { es: 'bumpiness también en z', en: 'bumpiness applied to z too' },
    what: {
      es: 'bumpiness escala las tres componentes, y al normalizar se anula: escala solo x e y.',
      en: 'bumpiness scales all three components, which normalising undoes: scale x and y only.',
    },
    edits: [['nTangent.xy *= bumpiness;', 'nTangent *= bumpiness;']],
  },
  {
    id: 'normal-texel-not-centred',
    page: 'normalMapping.html',
    kind: 'factor',
    catches: [],
    name: { es: 'texel del mapa sin centrar', en: 'normal-map texel not centred' },
    what: {
      es: 'Un texel del mapa está en [0, 1]: réstale 0.5 (o usa 2·t − 1) para obtener una dirección en [−1, 1].',
      en: 'A normal-map texel is in [0, 1]: subtract 0.5 (or take 2·t − 1) to get a direction in [−1, 1].',
    },
    edits: [['vec3 nTangent = texture2D(normalMap, vUv).rgb - 0.5;', 'vec3 nTangent = texture2D(normalMap, vUv).rgb;']],
  },
];
