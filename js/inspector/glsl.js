// The GLSL the inspector adds to its copy of the student's fragment shader: the captured value,
// and the function main ends with, which writes it as colour on screen or as the raw value into a
// float render target. NaN and infinities are told apart by their bits (floatBitsToUint, GLSL ES
// 3.00 section 8.4; three.js compiles ShaderMaterial as GLSL ES 3.00 on WebGL 2), not by `x != x`,
// which a compiler may fold away. The colours are the ones js/inspector/legend.js draws.

/** Present in every instrumented source: how the inspector tells its programs from the lesson's. */
export const MARK = 'labInspectValue';

/** What the output function writes (uniform labInspectMode). */
export const MODES = { colour: 0, xyz: 1, w: 2, shown: 3 };
/** How a value is coloured (uniform labInspectShow). */
export const SHOWS = { encoded: 0, raw: 1, scale: 2, bool: 3 };
/** The classes of a value, as the `shown` mode writes them in green. */
export const CLASSES = ['finite', 'nan', 'posInf', 'negInf'];

// Flat colours, linear bytes as shown (the renderer does not convert: js/viewer.js).
export const COLOURS = {
  nan: [0, 1, 0],
  posInf: [1, 1, 1],
  negInf: [1, 0, 0],
  negative: [0.2, 0.5, 1],
  positive: [1, 0.7, 0.1],
  false: [0.15, 0.15, 0.45],
  true: [1, 0.85, 0.1],
  missed: [0.3, 0.45],
};

const vec3 = ([r, g, b]) => `vec3(${[r, g, b].map((c) => c.toFixed(3)).join(', ')})`;

/** Declarations and the output function, inserted before the shader's first function. */
export const GLOBALS = `
vec4 ${MARK};
bool labInspectHit;
uniform int labInspectMode;
uniform int labInspectShow;
uniform int labInspectPick;
uniform int labInspectSize;
uniform float labInspectRange;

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
    return vec4(vec3(odd ? ${COLOURS.missed[0].toFixed(3)} : ${COLOURS.missed[1].toFixed(3)}), 1.0);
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

/** The statement main ends with. */
export const OUTPUT = `gl_FragColor = labInspectOutput(${MARK}, labInspectHit);`;
/** The statements main starts with (a global's initialiser must be a constant in GLSL ES 1.00). */
export const START = `${MARK} = vec4(0.0); labInspectHit = false;`;

/** The value of `expression` (of a listed type) packed into a vec4, unused components 0. */
export function pack(expression, { base, size }) {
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
