// Proposed rewrites of the lessons' fragment shaders: the same handout
// formula, the same values, less work per fragment. The pages are the course's solution and are
// not edited; the bench measures these next to the lesson so the report can say what each would
// gain, and the error columns show they stay at 0 LSB from the lesson. Pure string work.

// Phong and envMapping: the derivative fallback is a ?: whose other side the compiler evaluates
// for every fragment (a select, both operands computed). As an if/else only the fragments whose
// interpolated normal vanished normalise the face normal; the derivatives themselves stay
// outside the branch, where GLSL ES 3.00 (section 8.13.1) defines them.
const TERNARY_NORMAL =
  /vec3 n = normalLength2 > 1e-12 \? vNormal \* inversesqrt\(normalLength2\)\s*: normalize\(cross\(dFdx\(vPosition\), dFdy\(vPosition\)\)\);/;
const BRANCH_NORMAL = `vec3 faceNormal = cross(dFdx(vPosition), dFdy(vPosition));
  vec3 n;
  if (normalLength2 > 1e-12) n = vNormal * inversesqrt(normalLength2);
  else n = normalize(faceNormal);`;

// normalMapping: the face normal is normalised for every fragment and each fallback is a ?:.
const FRAME_LINES =
  /vec3 faceNormal = normalize\(cross\(dFdx\(vPosition\), dFdy\(vPosition\)\)\);\s*vec3 N = [^;]*;\s*vec3 T = [^;]*;\s*vec3 B = [^;]*;/;
const BRANCH_FRAME = `vec3 dpdx = dFdx(vPosition);
  vec3 faceNormal = cross(dpdx, dFdy(vPosition));
  vec3 N, T, B;
  if (dot(vNormal, vNormal) > 1e-12) N = normalize(vNormal); else N = normalize(faceNormal);
  if (dot(vTangent, vTangent) > 1e-12) T = normalize(vTangent); else T = normalize(dpdx);
  if (dot(vBitangent, vBitangent) > 1e-12) B = normalize(vBitangent); else B = cross(N, T);`;

const branchFallback = (s) =>
  TERNARY_NORMAL.test(s) ? s.replace(TERNARY_NORMAL, BRANCH_NORMAL) : FRAME_LINES.test(s) ? s.replace(FRAME_LINES, BRANCH_FRAME) : null;

// The light loop written out, one block per light, [i] -> [0], [1], ...: SwiftShader runs a
// loop as a loop (per-lane masks, dynamic indexing of the uniform arrays) where three.js's own
// shaders are unrolled by three before compiling (#pragma unroll_loop_start, which needs a
// literal bound, so it cannot take the lesson's NUM_LIGHTS). Same values; fixes the light count
// in the text, which the page's contract (README: NUM_LIGHTS is a #define) does not allow as is.
const LOOP = /for \(int i = 0; i < NUM_LIGHTS; i\+\+\) \{/;
export function unrollLights(source, count = 2) {
  const m = LOOP.exec(source);
  if (!m) return null;
  let depth = 1;
  let end = m.index + m[0].length;
  for (; depth > 0 && end < source.length; end++) {
    if (source[end] === '{') depth++;
    if (source[end] === '}') depth--;
  }
  const body = source.slice(m.index + m[0].length, end - 1);
  if (/\b(break|continue)\b/.test(body)) return null;
  const copies = Array.from({ length: count }, (_, k) => `{ // light ${k}${body.replace(/\[i\]/g, `[${k}]`)}}`);
  return `${source.slice(0, m.index)}${copies.join('\n  ')}${source.slice(end)}`;
}

export const PROPOSALS = {
  'branch-fallback': {
    label: 'proposal A: derivative fallback as if/else, not ?:',
    fragment: branchFallback,
  },
  unrolled: {
    label: 'proposal D: the two lights written out instead of the loop',
    fragment: (s) => unrollLights(s),
  },
};

export const proposalsFor = (fragment) => Object.keys(PROPOSALS).filter((id) => PROPOSALS[id].fragment(fragment) !== null);
