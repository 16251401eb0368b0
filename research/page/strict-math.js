// Strict-math mode (`strictMath=1`): makes undefined math visible on a renderer that hides it.
// GLSL ES 3.00 (section 8.2) leaves pow(x, y) undefined for x < 0 or x = 0 with y <= 0, and
// log/log2 for x <= 0; SwiftShader returns finite values there (|x|^y, 1.7e38, 0, -88), and its
// min/max/clamp drop a NaN operand, so an unclamped dot product raised to a power never shows
// in its pixels although a GPU may paint it black. The prelude below returns NaN in exactly the
// undefined cases and keeps NaN flowing through min, max and clamp; #defines then route the
// student's calls to it. A float render target read back then shows where the shader relies on
// undefined behaviour.

const TYPES = ['float', 'vec2', 'vec3', 'vec4'];
const BOOL = { float: 'bool', vec2: 'bvec2', vec3: 'bvec3', vec4: 'bvec4' };

function overloads(type) {
  const b = BOOL[type];
  const nan = `${type}(strict_nan())`;
  // Component-wise selection: mix(x, y, bvec) picks y where the flag is set (GLSL ES 3.00, 8.3).
  const pick = (value, flag) => (type === 'float' ? `(${flag} ? strict_nan() : ${value})` : `mix(${value}, ${nan}, ${flag})`);
  const anyNan = (a, c) => (type === 'float' ? `(isnan(${a}) || isnan(${c}))` : `strict_or(isnan(${a}), isnan(${c}))`);
  return `
${type} strict_pow(${type} x, ${type} y) {
  ${b} undefinedHere = ${type === 'float' ? '(x < 0.0) || (x == 0.0 && y <= 0.0)' : `strict_or(lessThan(x, ${type}(0.0)), strict_and(equal(x, ${type}(0.0)), lessThanEqual(y, ${type}(0.0))))`};
  return ${pick('pow(x, y)', 'undefinedHere')};
}
${type} strict_log(${type} x) { return ${pick('log(x)', type === 'float' ? 'x <= 0.0' : `lessThanEqual(x, ${type}(0.0))`)}; }
${type} strict_log2(${type} x) { return ${pick('log2(x)', type === 'float' ? 'x <= 0.0' : `lessThanEqual(x, ${type}(0.0))`)}; }
${type} strict_min(${type} a, ${type} c) { return ${pick('min(a, c)', anyNan('a', 'c'))}; }
${type} strict_max(${type} a, ${type} c) { return ${pick('max(a, c)', anyNan('a', 'c'))}; }
${type} strict_clamp(${type} x, ${type} lo, ${type} hi) { return strict_min(strict_max(x, lo), hi); }
${
  type === 'float'
    ? ''
    : `${type} strict_min(${type} a, float c) { return strict_min(a, ${type}(c)); }
${type} strict_max(${type} a, float c) { return strict_max(a, ${type}(c)); }
${type} strict_clamp(${type} x, float lo, float hi) { return strict_clamp(x, ${type}(lo), ${type}(hi)); }`
}`;
}

function boolHelpers() {
  return ['bvec2', 'bvec3', 'bvec4']
    .map(
      (
        b,
      ) => `${b} strict_or(${b} a, ${b} c) { return notEqual(${b.replace('b', '')}(a) + ${b.replace('b', '')}(c), ${b.replace('b', '')}(0.0)); }
${b} strict_and(${b} a, ${b} c) { return equal(${b.replace('b', '')}(a) * ${b.replace('b', '')}(c), ${b.replace('b', '')}(1.0)); }`,
    )
    .join('\n');
}

export const STRICT_MATH_PRELUDE = `// ---- strict-math prelude (research/page/strict-math.js): undefined math returns NaN ----
float strict_nan() { return uintBitsToFloat(0x7fc00000u); }
${boolHelpers()}
${TYPES.map(overloads).join('\n')}
#define pow strict_pow
#define log strict_log
#define log2 strict_log2
#define min strict_min
#define max strict_max
#define clamp strict_clamp
// ---- end of prelude ----
`;

/** The shader source with the strict-math prelude in front (line mapping accounts for it). */
export const withStrictMath = (source) => `${STRICT_MATH_PRELUDE}\n${source}`;
