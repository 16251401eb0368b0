// mediump emulated as IEEE half precision (the bench README): SwiftShader reports mediump as
// fp16 but computes it in fp32, so declaring mediump changes nothing there. This rewrites a
// fragment shader so that every intermediate value is rounded to fp16, as a GPU with real
// mediump ALUs would round it: the result of each + - * / and of each built-in function, each
// read of a uniform or varying, each element read from an array, and each float literal
// (rounded here, in JS). Rounding goes through packHalf2x16 / unpackHalf2x16 (GLSL ES 3.00,
// section 8.4; SwiftShader rounds to nearest even and keeps subnormals, measured), after a
// clamp to +-65520 so an overflow gives Inf as IEEE 754 does (SwiftShader returns NaN there).
// Pure: no DOM, so Node tests import it directly.
//
// What is not emulated: a GPU may evaluate a*b+c as one fused op, and the spec's minimum
// mediump range (2^-14 .. 2^14, GLSL ES 3.00 section 4.5.2) lets it flush subnormals to 0,
// which would be worse than what is shown here. The vertex shader stays highp, as GPUs run it.

import { rewriteRounding } from './glsl-rewrite.js';

export const FP16_PRELUDE = `// ---- fp16 emulation (research/page/fp16-emulation.js): every intermediate rounded to half ----
float fp16_round(float x) { return unpackHalf2x16(packHalf2x16(vec2(clamp(x, -65520.0, 65520.0), 0.0))).x; }
vec2 fp16_round(vec2 x) { return unpackHalf2x16(packHalf2x16(clamp(x, -65520.0, 65520.0))); }
vec3 fp16_round(vec3 x) { return vec3(fp16_round(x.xy), fp16_round(x.z)); }
vec4 fp16_round(vec4 x) { return vec4(fp16_round(x.xy), fp16_round(x.zw)); }
mat2 fp16_round(mat2 m) { return mat2(fp16_round(m[0]), fp16_round(m[1])); }
mat3 fp16_round(mat3 m) { return mat3(fp16_round(m[0]), fp16_round(m[1]), fp16_round(m[2])); }
mat4 fp16_round(mat4 m) { return mat4(fp16_round(m[0]), fp16_round(m[1]), fp16_round(m[2]), fp16_round(m[3])); }
${['int', 'ivec2', 'ivec3', 'ivec4', 'uint', 'uvec2', 'uvec3', 'uvec4'].map((t) => `${t} fp16_round(${t} x) { return x; }`).join('\n')}
// ---- end of fp16 emulation prelude ----
`;

// Built-ins whose float results are rounded (GLSL ES 3.00, section 8). The relational and
// boolean ones (lessThan, any, ...) return bools and stay as they are.
const BUILTINS = new Set(
  `radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2
log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod min max clamp mix step smoothstep length
distance dot cross normalize faceforward reflect refract matrixCompMult outerProduct transpose determinant inverse
texture texture2D textureCube textureLod texture2DLod textureCubeLod textureProj textureGrad texelFetch dFdx dFdy
fwidth strict_pow strict_log strict_log2 strict_min strict_max strict_clamp`.split(/\s+/),
);
/** Nearest IEEE half to x (ties to even, with subnormals); +-Infinity past the largest half. */
export function roundHalf(x) {
  if (!Number.isFinite(x) || x === 0) return x;
  const a = Math.abs(x);
  if (a >= 65520) return Math.sign(x) * Infinity;
  let e = Math.max(-14, Math.floor(Math.log2(a)));
  if (e > -14 && 2 ** e > a) e -= 1;
  const ulp = 2 ** (e - 10);
  const q = a / ulp;
  let n = Math.floor(q);
  if (q - n > 0.5 || (q - n === 0.5 && n % 2 === 1)) n += 1;
  return Math.sign(x) * n * ulp;
}

function floatLiteral(text) {
  const value = roundHalf(Number(text.replace(/[fF]$/, '')));
  if (!Number.isFinite(value)) return text; // overflows: the rounded operation gives Inf anyway
  const s = String(value);
  return /[.e]/.test(s) ? s : `${s}.0`;
}

/**
 * The fragment shader with fp16 rounding everywhere (the prelude is put in front). Throws an
 * Error naming this module and the line it could not read.
 */
export function emulateFp16(source) {
  const rewritten = rewriteRounding(source, {
    name: 'fp16-emulation',
    round: (code) => `fp16_round(${code})`,
    literal: floatLiteral,
    calls: BUILTINS,
  });
  return `${FP16_PRELUDE}${rewritten}`;
}
