// The mistakes students make in normalMapping.html (handout, section 5: the normal read from a
// DirectX-style tangent-space map, x and y scaled by bumpiness, brought to view space by the
// T, B, N frame, then the Blinn-Phong sum of section 3), as edits of the solution's shader text.
// `catches`: as in course/mistakes/phong.js.

export const NORMAL_MAPPING_MISTAKES = [
  {
    id: 'normal-no-green-flip',
    page: 'normalMapping.html',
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
    inspect: { inspect: 'bumpiness' },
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
    inspect: { inspect: 'bumpiness' },
    catches: ['bumpiness-max'],
    name: { es: 'bumpiness también en z', en: 'bumpiness applied to z too' },
    what: {
      es: 'bumpiness escala las tres componentes, y al normalizar se anula: escala solo x e y.',
      en: 'bumpiness scales all three components, which normalising undoes: scale x and y only.',
    },
    edits: [['nTangent.xy *= bumpiness;', 'nTangent *= bumpiness;']],
  },
  {
    id: 'normal-diffuse-decoded-twice',
    page: 'normalMapping.html',
    catches: ['default', 'bumpiness-max'],
    name: { es: 'textura decodificada dos veces', en: 'texture decoded from sRGB twice' },
    what: {
      es: 'from_sRGB() se aplica dos veces al color de la textura difusa: basta una.',
      en: "from_sRGB() is applied twice to the diffuse texture's colour: once is enough.",
    },
    edits: [['from_sRGB(texture2D(diffuseTexture, vUv).rgb)', 'from_sRGB(from_sRGB(texture2D(diffuseTexture, vUv).rgb))']],
  },
  {
    id: 'normal-texture-not-decoded',
    page: 'normalMapping.html',
    catches: ['default', 'bumpiness-max'],
    name: { es: 'textura sin decodificar de sRGB', en: 'texture not decoded from sRGB' },
    what: {
      es: 'El color de la textura difusa está en sRGB: pásalo por from_sRGB() antes de usarlo como c_diff.',
      en: "The diffuse texture's colour is stored in sRGB: pass it through from_sRGB() before using it as c_diff.",
    },
    edits: [['vec3 cDiff = from_sRGB(texture2D(diffuseTexture, vUv).rgb);', 'vec3 cDiff = texture2D(diffuseTexture, vUv).rgb;']],
  },
  {
    id: 'normal-no-normal-matrix',
    page: 'normalMapping.html',
    inspect: { inspect: 'vNormal' },
    catches: ['grey-bumpy', 'fixed-lights'],
    name: { es: 'normal sin normalMatrix', en: 'normal not transformed by normalMatrix' },
    what: {
      es: 'La normal geométrica se pasa en espacio del objeto; en el vertex shader hay que llevarla a espacio de la cámara con normalMatrix.',
      en: 'The geometric normal is passed in object space; the vertex shader must bring it to view space with normalMatrix.',
    },
    edits: [['vNormal = normalMatrix * normal;', 'vNormal = normal;']],
  },
  {
    id: 'normal-tangents-not-to-view',
    page: 'normalMapping.html',
    inspect: { inspect: 'vTangent' },
    catches: [],
    name: { es: 'tangente y bitangente sin pasar a cámara', en: 'tangent frame not transformed to view space' },
    what: {
      es: 'La tangente y la bitangente llegan en espacio del objeto: transfórmalas a espacio de la cámara en el vertex shader (con la parte 3×3 de modelViewMatrix).',
      en: 'The tangent and bitangent arrive in object space: transform them to view space in the vertex shader (by the upper 3×3 of modelViewMatrix).',
    },
    edits: [
      ['vTangent = mat3(modelViewMatrix) * tangent;', 'vTangent = tangent;'],
      ['vBitangent = mat3(modelViewMatrix) * bitangent;', 'vBitangent = bitangent;'],
    ],
  },
];
