// The GLSL the inspector adds to its copy of the student's fragment shader: the captured value,
// and the function main ends with, which writes it as colour on screen or as the raw value into a
// float render target. NaN and infinities are told apart by their bits (floatBitsToUint, GLSL ES
// 3.00 section 8.4; three.js compiles ShaderMaterial as GLSL ES 3.00 on WebGL 2), not by `x != x`,
// which a compiler may fold away. The colours are the ones the legend draws.

/** Present in every instrumented source: how the inspector tells its programs from the lesson's. */
export const MARK = 'labInspectValue';

/** What the output function writes (uniform labInspectMode). */
export const MODES = { colour: 0, xyz: 1, w: 2, shown: 3 };
/** How a value is coloured (uniform labInspectShow). */
export const SHOWS = { encoded: 0, raw: 1, scale: 2, bool: 3 };
/** The classes of a value, as the `shown` mode writes them in green. */
export const CLASSES = ['finite', 'nan', 'posInf', 'negInf'];

// The colours as drawn: bytes of the canvas (the viewer's renderer does not convert).
// NaN, +Inf, -Inf and the two ends of the signed scale are at least 30 apart in CIEDE2000, every
// pair, for normal vision and for protanopes, deuteranopes and tritanopes (Machado et al. 2009,
// severity 1; the colour-vision unit test measures it): -Inf a deep blue past the scale's blue
// end, +Inf white past its orange end, NaN a brick red off both. "Not reached" is a grey checker.
const BYTES = {
  nan: [169, 51, 0],
  posInf: [255, 255, 255],
  negInf: [0, 45, 201],
  negative: [0, 165, 252],
  positive: [255, 164, 0],
  false: [38, 38, 115],
  true: [255, 217, 26],
};
/** The same colours in [0, 1]; `missed` the checker's two greys. */
export const COLOURS = {
  ...Object.fromEntries(Object.entries(BYTES).map(([k, rgb]) => [k, rgb.map((b) => b / 255)])),
  missed: [77 / 255, 115 / 255],
};

// Six decimals: every byte k/255 written so the framebuffer rounds it back to k.
const vec3 = ([r, g, b]) => `vec3(${[r, g, b].map((c) => c.toFixed(6)).join(', ')})`;

/** Declarations and the output function, inserted before the shader's first function. */
export const GLOBALS = `
vec4 ${MARK};
bool labInspectHit;
uniform int labInspectMode;
uniform int labInspectShow;
uniform int labInspectPick;
uniform int labInspectSize;
uniform float labInspectRange;
uniform int labInspectColumn;
uniform vec4 labInspectVector;

int labInspectClassOf(float x) {
  uint bits = floatBitsToUint(x);
  if ((bits & 0x7f800000u) != 0x7f800000u) return 0;
  if ((bits & 0x007fffffu) != 0u) return 1;
  return (bits & 0x80000000u) != 0u ? 3 : 2;
}

int labInspectClassOfVector(vec4 v) {
  int found = 0;
  for (int k = 0; k < 4; k++) {
    if (k >= labInspectSize) break;
    int c = labInspectClassOf(v[k]);
    if (c == 1) return 1;
    if (found == 0) found = c;
  }
  return found;
}

float labInspectScalar(vec4 v) {
  return labInspectPick == 4 ? length(v) : v[labInspectPick];
}

vec4 labInspectOutput(vec4 v, bool hit) {
  float reached = hit ? 1.0 : 0.5;
  if (labInspectMode == ${MODES.xyz}) return vec4(v.xyz, reached);
  if (labInspectMode == ${MODES.w}) return vec4(v.w, 0.0, 0.0, reached);
  bool vector = labInspectShow == ${SHOWS.encoded} || labInspectShow == ${SHOWS.raw};
  float s = labInspectScalar(v);
  int c = labInspectShow == ${SHOWS.bool} ? 0 : vector ? labInspectClassOfVector(v) : labInspectClassOf(s);
  if (labInspectMode == ${MODES.shown}) return vec4(s, float(c), 0.0, reached);
  if (!hit) {
    bool odd = mod(floor(gl_FragCoord.x / 8.0) + floor(gl_FragCoord.y / 8.0), 2.0) > 0.5;
    return vec4(vec3(odd ? ${COLOURS.missed[0].toFixed(6)} : ${COLOURS.missed[1].toFixed(6)}), 1.0);
  }
  if (c == 1) return vec4(${vec3(COLOURS.nan)}, 1.0);
  if (c == 2) return vec4(${vec3(COLOURS.posInf)}, 1.0);
  if (c == 3) return vec4(${vec3(COLOURS.negInf)}, 1.0);
  if (labInspectShow == ${SHOWS.encoded}) return vec4(0.5 + 0.5 * v.xyz, 1.0);
  if (labInspectShow == ${SHOWS.raw}) return vec4(clamp(v.xyz, 0.0, 1.0), 1.0);
  if (labInspectShow == ${SHOWS.bool}) return vec4(v.x > 0.5 ? ${vec3(COLOURS.true)} : ${vec3(COLOURS.false)}, 1.0);
  float t = clamp(s / labInspectRange, -1.0, 1.0);
  return vec4(t < 0.0 ? -t * ${vec3(COLOURS.negative)} : t * ${vec3(COLOURS.positive)}, 1.0);
}
`;

/** The statement main ends with, and goes before each `return` of main. */
export const OUTPUT = `gl_FragColor = labInspectOutput(${MARK}, labInspectHit);`;
/** The statements main starts with (a global's initialiser must be a constant in GLSL ES 1.00). */
export const START = `${MARK} = vec4(0.0); labInspectHit = false;`;

/**
 * What a matrix shows, as a function of its type (`mat3`, `mat2x4`, ...: C columns of R rows):
 * column labInspectColumn, or, when that is -1 (or past the last), the matrix times the first C
 * components of labInspectVector; packed as pack() packs a vecR.
 */
export function matrixFunction({ type, size: rows, columns }) {
  const column = (k) => `  if (labInspectColumn == ${k}) return ${pack(`m[${k}]`, { base: 'float', size: rows })};`;
  const vector = columns === 4 ? 'labInspectVector' : `labInspectVector.${'xyzw'.slice(0, columns)}`;
  return `
vec4 labInspectMatrix(${type} m) {
${Array.from({ length: columns }, (_, k) => column(k)).join('\n')}
  return ${pack(`m * ${vector}`, { base: 'float', size: rows })};
}
`;
}

// A vertex shader's variable reaches the picture through a varying of its own: the copy of the
// vertex shader writes the captured value and whether the statement ran, and a fragment shader
// of the inspector's draws it as it draws a fragment shader's value. A pixel whose triangle's
// vertices did not all run the statement gets a hit below 1 and shows "not reached".
/** Declarations of the copy of a vertex shader, inserted before its first function. */
export const VERTEX_GLOBALS = `
varying vec4 labInspectCarried;
varying float labInspectCarriedHit;
uniform int labInspectColumn;
uniform vec4 labInspectVector;
`;
/** The statements the copy of a vertex shader's main starts with. */
export const VERTEX_START = 'labInspectCarried = vec4(0.0); labInspectCarriedHit = 0.0;';
/** The capture in a copy of a vertex shader of `expression`, already packed. */
export const vertexCapture = (packed) => `labInspectCarried = ${packed}; labInspectCarriedHit = 1.0;`;
/** The fragment shader beside the copy of a vertex shader. */
export const CARRIED_FRAGMENT = `
varying vec4 labInspectCarried;
varying float labInspectCarriedHit;
${GLOBALS}
void main() {
  ${MARK} = labInspectCarried;
  labInspectHit = labInspectCarriedHit > 0.9999;
  ${OUTPUT}
}
`;

/** The value of `expression` (of a listed type) packed into a vec4, unused components 0. */
export function pack(expression, { base, size, columns = 0 }) {
  if (columns) return `labInspectMatrix(${expression})`;
  const asFloat =
    base === 'float'
      ? expression
      : base === 'int'
        ? size === 1
          ? `float(${expression})`
          : `vec${size}(${expression})`
        : size === 1
          ? `(${expression} ? 1.0 : 0.0)`
          : `vec${size}(${expression})`;
  return size === 4
    ? `vec4(${asFloat})`
    : `vec4(${asFloat}, ${Array(4 - size)
        .fill('0.0')
        .join(', ')})`;
}
