// The mistakes students make in phong.html (handout, section 3: the Blinn-Phong sum in view
// space, per fragment, with from_sRGB on the diffuse texture), each as edits of the solution's
// shader text (course/mistakes/edits.js). `catches`: the public scenes (lesson/scenes.json) that
// must fail it in every engine (tests/engines/calibration.test.js), under the limits of a renderer
// other than the references' too (lesson/metric.js); a subtle mistake only the grader's own
// renderer shows has none, and still fails at least two public scenes there
// (tests/tools/mistakes.test.js).

const SUM = 'I += (cDiff + cSpec * pow(nDotH, m)) * lightColors[i] * nDotL / r2;';

export const PHONG_MISTAKES = [
  {
    id: 'phong-no-inverse-square',
    page: 'phong.html',
    catches: ['default', 'side-light'],
    name: { es: 'falta 1/r²', en: 'no 1/r²' },
    what: {
      es: 'La luz no se atenúa con la distancia: cada luz debe dividirse por r², el cuadrado de la distancia del punto a la luz.',
      en: 'The light does not fall off with distance: divide each light by r², the squared distance from the point to the light.',
    },
    edits: [[' * lightColors[i] * nDotL / r2;', ' * lightColors[i] * nDotL;']],
  },
  {
    id: 'phong-no-ndotl-on-specular',
    page: 'phong.html',
    catches: ['side-light', 'rough'],
    name: { es: 'término especular sin n·l', en: 'specular term without n·l' },
    what: {
      es: 'El factor n·l multiplica solo la parte difusa; en la ecuación del guion multiplica la suma de la difusa y la especular.',
      en: "n·l multiplies only the diffuse part; in the handout's equation it multiplies the sum of the diffuse and the specular terms.",
    },
    edits: [[SUM, 'I += (cDiff * nDotL + cSpec * pow(nDotH, m)) * lightColors[i] / r2;']],
  },
  {
    id: 'phong-world-space',
    page: 'phong.html',
    inspect: { inspect: 'vPosition' },
    catches: ['side-light', 'earth-above'],
    name: { es: 'iluminación en espacio del mundo', en: 'lighting in world space' },
    what: {
      es: 'Posición y normal están en espacio del mundo, pero las luces llegan en espacio de la cámara: haz todos los cálculos en espacio de la cámara (modelViewMatrix, normalMatrix).',
      en: 'Position and normal are in world space while the lights arrive in view space: do every computation in view space (modelViewMatrix, normalMatrix).',
    },
    edits: [
      ['vPosition = viewPosition.xyz;', 'vPosition = (modelMatrix * vec4(position, 1.0)).xyz;'],
      ['vNormal = normalMatrix * normal;', 'vNormal = mat3(modelMatrix) * normal;'],
      ['vec3 v = normalize(-vPosition);', 'vec3 v = normalize(cameraPosition - vPosition);'],
    ],
  },
  {
    id: 'phong-no-normal-matrix',
    page: 'phong.html',
    inspect: { inspect: 'vNormal' },
    catches: ['side-light', 'earth-above'],
    name: { es: 'normal sin normalMatrix', en: 'normal not transformed by normalMatrix' },
    what: {
      es: 'La normal se pasa tal cual llega (espacio del objeto); en el vertex shader hay que llevarla a espacio de la cámara con normalMatrix.',
      en: 'The normal is passed on as it comes (object space); the vertex shader must bring it to view space with normalMatrix.',
    },
    edits: [['vNormal = normalMatrix * normal;', 'vNormal = normal;']],
  },
  {
    id: 'phong-normal-not-renormalised',
    page: 'phong.html',
    inspect: { inspect: 'vNormal', inspectAs: 'length' },
    catches: [],
    name: { es: 'normal sin renormalizar', en: 'normal not renormalised' },
    what: {
      es: 'La normal interpolada no mide 1: normalízala en el fragment shader antes de los productos escalares.',
      en: 'The interpolated normal is not unit length: normalise it in the fragment shader before the dot products.',
    },
    edits: [
      [
        `vec3 n = normalLength2 > 1e-12 ? vNormal * inversesqrt(normalLength2)
                                 : normalize(cross(dFdx(vPosition), dFdy(vPosition)));`,
        'vec3 n = vNormal;',
      ],
    ],
  },
  {
    id: 'phong-texture-not-decoded',
    page: 'phong.html',
    catches: ['default', 'earth-above'],
    name: { es: 'textura sin decodificar de sRGB', en: 'texture not decoded from sRGB' },
    what: {
      es: 'El color de la textura está en sRGB: pásalo por from_sRGB() antes de usarlo como c_diff.',
      en: "The texture's colour is stored in sRGB: pass it through from_sRGB() before using it as c_diff.",
    },
    edits: [['vec3 cDiff = from_sRGB(texture2D(diffuseTexture, vUv).rgb);', 'vec3 cDiff = texture2D(diffuseTexture, vUv).rgb;']],
  },
  {
    id: 'phong-output-not-encoded',
    page: 'phong.html',
    catches: ['default', 'earth-above'],
    name: { es: 'salida sin codificar a sRGB', en: 'output not encoded to sRGB' },
    what: {
      es: 'La intensidad calculada es lineal: la última línea debe escribir to_sRGB(exposure * I), como en el esqueleto.',
      en: 'The intensity computed is linear: the last line must write to_sRGB(exposure * I), as the skeleton does.',
    },
    edits: [['gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);', 'gl_FragColor = vec4(exposure * I, 1.0);']],
  },
];
