// The mistakes of the lit pages' Blinn-Phong sum (handout, section 3), the same on every lit page:
// a factor left out, added or wrong, a sign, Phong's lobe for Blinn's, exposure applied after the
// encoding. Each is one edit of the solution's lines, written once here and made on each page.
import { PREFIX, LIT_PAGES, SUM, ENCODE } from './steps.js';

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

/** The sum's mistakes on every lit page: { id, page, kind, name, what, edits }, as the other kinds' entries. */
export function lightingEntries() {
  return LIT_PAGES.flatMap((page) =>
    LIGHTING.map(([id, kind, name, what, edits]) => ({ id: `${PREFIX[page]}-${id}`, page, kind, name, what, edits })),
  );
}
