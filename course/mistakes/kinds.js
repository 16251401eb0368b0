// The kinds of mistake real students make, each defined once on the quantity or step it affects
// (the lessons' steps) and made on every lesson page that has it: a vector not of unit
// length, a transform in the wrong space, as a point or in the wrong order, a conversion missed or
// done twice, a factor of the Blinn-Phong sum left out or wrong, a sign, two steps in the wrong
// order. Each entry is { id, page, kind, name: { es, en }, what: { es, en }, edits, catches }.
// The sum's factors and signs are one table of edits; the other kinds are made from the steps'
// quantities here.
import { PREFIX, UNIT_VECTORS, TRANSFORMS, CONVERSIONS } from './steps.js';
import { lightingEntries } from './lighting.js';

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

/** Every generated entry (without `catches`: the catalogue adds them). */
export function generatedMistakes() {
  return [...lightingEntries(), ...conversionEntries(), ...unitVectorEntries(), ...transformEntries()];
}
