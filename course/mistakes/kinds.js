// The kinds of mistake real students make, each defined once on the quantity or step it affects
// (the lessons' steps) and made on every lesson page that has it: a vector not of unit
// length, a transform in the wrong space, as a point or in the wrong order, a conversion missed or
// done twice, a factor of the Blinn-Phong sum left out or wrong, a sign, two steps in the wrong
// order. Each entry is { id, page, kind, name: { es, en }, what: { es, en }, edits, catches }.
import { PREFIX, UNIT_VECTORS, TRANSFORMS, CONVERSIONS, LIT_PAGES, SUM, ENCODE } from './steps.js';

const cap = (s) => s[0].toUpperCase() + s.slice(1);
const lines = (x) => (Array.isArray(x) ? x : [x]);
const pairUp = (from, to) => lines(from).map((f, i) => [f, lines(to)[i]]);

function unitVectorEntries() {
  return UNIT_VECTORS.flatMap((q) =>
    Object.entries(q.pages).map(([page, { text, raw }]) => ({
      id: `${PREFIX[page]}-${q.slug}-not-normalised`,
      page,
      kind: 'not-normalised',
      name: { es: `${q.name.es} sin normalizar`, en: `${q.name.en} not normalised` },
      what: {
        es: `${cap(q.name.es)} debe medir 1 y no se normaliza (interpolar, sumar o transformar cambia su longitud): normalízalo antes de usarlo.`,
        en: `${cap(q.name.en)} must be of unit length and is not normalised (interpolating, adding or transforming changes its length): normalise it before using it.`,
      },
      edits: [[text, raw]],
    })),
  );
}

const TRANSFORM_WAYS = {
  object: {
    id: 'object-space',
    name: (q, m) => ({ es: `${q.es} sin ${m} (espacio del objeto)`, en: `${q.en} not transformed by ${m} (object space)` }),
    what: (q, m) => ({
      es: `${cap(q.es)} llega en espacio del objeto; en el vertex shader hay que llevarla a espacio de la cámara con ${m}.`,
      en: `${cap(q.en)} arrives in object space; the vertex shader must bring it to view space with ${m}.`,
    }),
  },
  point: {
    id: 'as-point',
    name: (q) => ({ es: `${q.es} transformada como un punto (w = 1)`, en: `${q.en} transformed as a point (w = 1)` }),
    what: (q) => ({
      es: `${cap(q.es)} es una dirección: con w = 1 la traslación de modelViewMatrix la desplaza. Una dirección se transforma con la matriz 3×3 (w = 0).`,
      en: `${cap(q.en)} is a direction: with w = 1 the translation of modelViewMatrix moves it. A direction is transformed by the 3×3 matrix (w = 0).`,
    }),
  },
  order: {
    id: 'wrong-order',
    name: (q) => ({ es: `${q.es}: vector y matriz en orden inverso`, en: `${q.en}: vector and matrix in the wrong order` }),
    what: (q, m) => ({
      es: `En GLSL v * M multiplica por la traspuesta de M: escribe ${m} * v para transformar ${q.es}.`,
      en: `In GLSL v * M multiplies by the transpose of M: write ${m} * v to transform ${q.en}.`,
    }),
  },
};

function transformEntries() {
  return TRANSFORMS.flatMap((q) =>
    Object.entries(q.pages).flatMap(([page, texts]) =>
      Object.entries(TRANSFORM_WAYS)
        .filter(([way]) => texts[way])
        .map(([way, w]) => ({
          id: `${PREFIX[page]}-${q.slug}-${w.id}`,
          page,
          kind: `transform-${w.id}`,
          name: w.name(q.name, q.matrix),
          what: w.what(q.name, q.matrix),
          edits: pairUp(texts.text, texts[way]),
        })),
    ),
  );
}

const CONVERSION_WAYS = {
  decode: {
    missed: [
      'texture-not-decoded',
      { es: 'textura sin decodificar de sRGB', en: 'texture not decoded from sRGB' },
      {
        es: 'El color de la textura está en sRGB: pásalo por from_sRGB() antes de usarlo como c_diff.',
        en: "The texture's colour is stored in sRGB: pass it through from_sRGB() before using it as c_diff.",
      },
    ],
    twice: [
      'texture-decoded-twice',
      { es: 'textura decodificada de sRGB dos veces', en: 'texture decoded from sRGB twice' },
      {
        es: 'from_sRGB() se aplica dos veces al color de la textura: basta una.',
        en: "from_sRGB() is applied twice to the texture's colour: once is enough.",
      },
    ],
  },
  encode: {
    missed: [
      'output-not-encoded',
      { es: 'salida sin codificar a sRGB', en: 'output not encoded to sRGB' },
      {
        es: 'La intensidad calculada es lineal: la última línea debe escribir to_sRGB(exposure * I), como en el esqueleto.',
        en: 'The intensity computed is linear: the last line must write to_sRGB(exposure * I), as the skeleton does.',
      },
    ],
    twice: [
      'output-encoded-twice',
      { es: 'salida codificada a sRGB dos veces', en: 'output encoded to sRGB twice' },
      {
        es: 'to_sRGB() se aplica dos veces a la salida: basta una, al final.',
        en: 'to_sRGB() is applied twice to the output: once, at the end, is enough.',
      },
    ],
  },
};

function conversionEntries() {
  return Object.entries(CONVERSIONS).flatMap(([step, pages]) =>
    Object.entries(pages).flatMap(([page, texts]) =>
      Object.entries(CONVERSION_WAYS[step]).map(([way, [id, name, what]]) => ({
        id: `${PREFIX[page]}-${id}`,
        page,
        kind: `conversion-${way}`,
        name,
        what,
        edits: [[texts.text, texts[way]]],
      })),
    ),
  );
}

// The factors and steps of the lit pages' sum (handout, section 3), each left out, added or wrong.
const LIGHTING = [
  [
    'no-ndotl-on-specular',
    'factor',
    { es: 'término especular sin n·l', en: 'specular term without n·l' },
    {
      es: 'El factor n·l multiplica solo la parte difusa; en la ecuación del guion multiplica la suma de la difusa y la especular.',
      en: "n·l multiplies only the diffuse part; in the handout's equation it multiplies the sum of the diffuse and the specular terms.",
    },
    [[SUM, 'I += (cDiff * nDotL + cSpec * pow(nDotH, m)) * lightColors[i] / r2;']],
  ],
  [
    'no-ndotl',
    'factor',
    { es: 'falta n·l', en: 'no n·l' },
    {
      es: 'La luz no depende del ángulo con que llega: la suma debe multiplicarse por n·l.',
      en: 'The light does not depend on the angle it arrives at: the sum must be multiplied by n·l.',
    },
    [[SUM, 'I += (cDiff + cSpec * pow(nDotH, m)) * lightColors[i] / r2;']],
  ],
  [
    'no-inverse-square',
    'factor',
    { es: 'falta 1/r²', en: 'no 1/r²' },
    {
      es: 'La luz no se atenúa con la distancia: cada luz debe dividirse por r², el cuadrado de la distancia del punto a la luz.',
      en: 'The light does not fall off with distance: divide each light by r², the squared distance from the point to the light.',
    },
    [[' * lightColors[i] * nDotL / r2;', ' * lightColors[i] * nDotL;']],
  ],
  [
    'inverse-distance',
    'factor',
    { es: '1/r en lugar de 1/r²', en: '1/r instead of 1/r²' },
    {
      es: 'La luz se divide por la distancia r; la ley del inverso del cuadrado divide por r².',
      en: 'The light is divided by the distance r; the inverse-square law divides by r².',
    },
    [[' * lightColors[i] * nDotL / r2;', ' * lightColors[i] * nDotL / sqrt(r2);']],
  ],
  [
    'no-specular',
    'factor',
    { es: 'falta el término especular', en: 'no specular term' },
    {
      es: 'Solo se suma la parte difusa: falta c_spec (n·h)^m.',
      en: 'Only the diffuse part is summed: c_spec (n·h)^m is missing.',
    },
    [[SUM, 'I += cDiff * lightColors[i] * nDotL / r2;']],
  ],
  [
    'exponent-is-roughness',
    'factor',
    { es: 'exponente m = roughness', en: 'exponent m = roughness' },
    {
      es: 'El exponente del brillo es m = 1/roughness, no roughness.',
      en: 'The highlight exponent is m = 1/roughness, not roughness.',
    },
    [['float m = 1.0 / roughness;', 'float m = roughness;']],
  ],
  [
    'ndotl-not-clamped',
    'factor',
    { es: 'n·l sin limitar a 0', en: 'n·l not clamped at 0' },
    {
      es: 'Una luz por detrás de la superficie resta luz: limita n·l con max(…, 0.0).',
      en: 'A light behind the surface takes light away: clamp n·l with max(…, 0.0).',
    },
    [['float nDotL = max(dot(n, l), 0.0);', 'float nDotL = dot(n, l);']],
  ],
  [
    'no-exposure',
    'factor',
    { es: 'falta exposure', en: 'exposure not applied' },
    {
      es: 'El slider de exposición no cambia nada: la salida es to_sRGB(exposure * I).',
      en: 'The exposure slider changes nothing: the output is to_sRGB(exposure * I).',
    },
    [[ENCODE, 'gl_FragColor = vec4(to_sRGB(I), 1.0);']],
  ],
  [
    'output-alpha-zero',
    'factor',
    { es: 'alfa de salida 0', en: 'output alpha 0' },
    {
      es: 'gl_FragColor debe tener alfa 1: con alfa 0 el lienzo es transparente y no se ve el color calculado (se lee negro).',
      en: 'gl_FragColor must have alpha 1: with alpha 0 the canvas is transparent and the colour computed is not seen (it reads back black).',
    },
    [[ENCODE, 'gl_FragColor = vec4(to_sRGB(exposure * I), 0.0);']],
  ],
  [
    'exposure-after-encoding',
    'order',
    { es: 'exposure aplicada tras codificar', en: 'exposure applied after encoding' },
    {
      es: 'exposure escala la intensidad lineal, antes de to_sRGB(): to_sRGB(exposure * I).',
      en: 'exposure scales the linear intensity, before to_sRGB(): to_sRGB(exposure * I).',
    },
    [[ENCODE, 'gl_FragColor = vec4(exposure * to_sRGB(I), 1.0);']],
  ],
  [
    'phong-lobe',
    'model',
    { es: 'r·v de Phong en lugar de n·h', en: "Phong's r·v instead of n·h" },
    {
      es: 'El guion usa Blinn-Phong: el brillo es (n·h)^m con h el vector medio de l y v, no (r·v)^m.',
      en: 'The handout uses Blinn-Phong: the highlight is (n·h)^m with h halfway between l and v, not (r·v)^m.',
    },
    [['float nDotH = max(dot(n, h), 0.0);', 'float nDotH = max(dot(reflect(-l, n), v), 0.0);']],
  ],
  [
    'v-reversed',
    'sign',
    { es: 'v del punto hacia fuera de la cámara', en: 'v pointing away from the camera' },
    {
      es: 'v va del punto a la cámara, que está en el origen del espacio de la cámara: -vPosition.',
      en: 'v goes from the point to the camera, at the origin of view space: -vPosition.',
    },
    [['vec3 v = normalize(-vPosition);', 'vec3 v = normalize(vPosition);']],
  ],
  [
    'l-reversed',
    'sign',
    { es: 'l de la luz al punto', en: 'l from the light to the point' },
    {
      es: 'l va del punto a la luz: lightPositions[i] - vPosition.',
      en: 'l goes from the point to the light: lightPositions[i] - vPosition.',
    },
    [['vec3 toLight = lightPositions[i] - vPosition;', 'vec3 toLight = vPosition - lightPositions[i];']],
  ],
];

function lightingEntries() {
  return LIT_PAGES.flatMap((page) =>
    LIGHTING.map(([id, kind, name, what, edits]) => ({ id: `${PREFIX[page]}-${id}`, page, kind, name, what, edits })),
  );
}

/** Every generated entry (without `catches`: the catalogue adds them). */
export function generatedMistakes() {
  return [...lightingEntries(), ...conversionEntries(), ...unitVectorEntries(), ...transformEntries()];
}
