// The state keys the research plugin adds to a page: the accuracy /
// speed variants, the error view, the frame-time readout and strict math. Rows as in
// the layer's settings table; `lessons` lists the pages that offer a key (Gouraud and the sphere's tessellation
// only mean something on phong; the error view compares with the per-fragment highp shading of
// the two lit lessons). Their defaults are the lessons as written.
import { bool, choice } from '../../js/keys.js';

const label = (en, es) => ({ en, es });
const numberChoice = (values) => ({ parse: Number, format: (v) => String(v), values });

export const RESEARCH_KEYS = {
  strictMath: {
    ...bool,
    default: false,
    folder: 'accuracy',
    label: label('Strict math (NaN)', 'Matemática estricta (NaN)'),
    tip: label(
      'Undefined pow/log/log2 give NaN and min/max/clamp keep NaN, as the GLSL spec allows (research/page/strict-math.js).',
      'pow/log/log2 indefinidos dan NaN y min/max/clamp conservan NaN, como permite la especificación de GLSL (research/page/strict-math.js).',
    ),
  },
  shading: {
    ...choice(['fragment', 'gouraud']),
    default: 'fragment',
    folder: 'accuracy',
    lessons: ['phong'],
    label: label('Shading', 'Sombreado'),
    tip: label(
      'Where the Blinn-Phong sum is evaluated: per fragment as the lesson does, or per vertex and interpolated (Gouraud). Your shader is not changed.',
      'Dónde se evalúa la suma de Blinn-Phong: en cada fragment, como en la práctica, o en cada vértice e interpolada (Gouraud). Tu shader no se modifica.',
    ),
    valueLabels: { fragment: label('Per fragment', 'Por fragment'), gouraud: label('Per vertex (Gouraud)', 'Por vértice (Gouraud)') },
  },
  precision: {
    ...choice(['highp', 'mediump']),
    default: 'highp',
    folder: 'accuracy',
    lessons: ['phong', 'normalMapping'],
    label: label('Float precision', 'Precisión de float'),
    tip: label(
      'mediump rounds every intermediate value to 16-bit floats (emulated: this renderer computes mediump in 32 bits).',
      'mediump redondea cada valor intermedio a float de 16 bits (emulado: este renderizador calcula mediump con 32 bits).',
    ),
    valueLabels: { highp: label('highp (fp32)', 'highp (fp32)'), mediump: label('mediump (fp16, emulated)', 'mediump (fp16, emulado)') },
  },
  srgb: {
    ...choice(['exact', 'gamma22']),
    default: 'exact',
    folder: 'accuracy',
    lessons: ['phong', 'normalMapping'],
    label: label('sRGB curve', 'Curva sRGB'),
    tip: label(
      'The exact sRGB curves given in the page, or the common pow(x, 2.2) approximation in their place.',
      'Las curvas sRGB exactas que da la página, o en su lugar la aproximación habitual pow(x, 2.2).',
    ),
    valueLabels: { exact: label('Exact', 'Exacta'), gamma22: label('pow(x, 2.2)', 'pow(x, 2.2)') },
  },
  sphereSegments: {
    ...numberChoice([0, 16, 64, 256]),
    default: 0,
    folder: 'accuracy',
    lessons: ['phong'],
    label: label('Sphere segments', 'Segmentos de la esfera'),
    tip: label(
      'Draws the sphere with more or fewer triangles (longitude × latitude segments; the bundled sphere.obj has 64×32).',
      'Dibuja la esfera con más o menos triángulos (segmentos de longitud × latitud; la sphere.obj incluida tiene 64×32).',
    ),
    valueLabels: {
      0: label('sphere.obj', 'sphere.obj'),
      16: label('16×8', '16×8'),
      64: label('64×32', '64×32'),
      256: label('256×128', '256×128'),
    },
  },
  mipmaps: {
    ...bool,
    default: true,
    folder: 'accuracy',
    lessons: ['phong', 'normalMapping', 'envMapping'],
    label: label('Mipmaps', 'Mipmaps'),
    tip: label(
      'Samples the textures with their mipmaps (as loaded) or from the full-size image only.',
      'Muestrea las texturas con sus mipmaps (tal como se cargan) o sólo desde la imagen a tamaño completo.',
    ),
  },
  errorView: {
    ...bool,
    default: false,
    folder: 'accuracy',
    lessons: ['phong', 'normalMapping'],
    label: label('Error vs reference', 'Error frente a la referencia'),
    tip: label(
      'Shows, instead of the picture, how many 8-bit steps each pixel is away from the per-fragment highp shading of the lesson.',
      'Muestra, en lugar de la imagen, a cuántos pasos de 8 bits está cada píxel del sombreado por fragment en highp de la práctica.',
    ),
  },
  stats: {
    ...bool,
    default: false,
    folder: 'accuracy',
    label: label('Frame time', 'Tiempo por fotograma'),
    tip: label(
      'Shows how long each frame takes to draw with the current choices.',
      'Muestra cuánto tarda en dibujarse cada fotograma con las opciones actuales.',
    ),
  },
};

export const RESEARCH_FOLDERS = { accuracy: label('Accuracy / speed', 'Precisión / velocidad') };

export const RESEARCH_STRINGS = {
  en: {
    errorViewLegend: "Error vs the lesson's per-fragment highp shading: largest |difference| of r, g, b per pixel, in 8-bit steps (LSB)",
    statsReadout: '{variant}: frame {ms} ms, median {median} ms of {n} · {width}×{height}',
    tip_statsReadout: 'Time to draw a frame and read one pixel back. Click to time 30 frames in a row.',
  },
  es: {
    errorViewLegend:
      'Error frente al sombreado por fragment en highp de la práctica: mayor |diferencia| de r, g, b en cada píxel, en pasos de 8 bits (LSB)',
    statsReadout: '{variant}: fotograma {ms} ms, mediana {median} ms de {n} · {width}×{height}',
    tip_statsReadout: 'Tiempo de dibujar un fotograma y leer un píxel. Pulsa para medir 30 fotogramas seguidos.',
  },
};

/** Whether a research key holds its default (the lesson as written). */
export const isDefault = (key, value) => RESEARCH_KEYS[key].format(value) === RESEARCH_KEYS[key].format(RESEARCH_KEYS[key].default);
