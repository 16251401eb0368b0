// Correct rewrites of the solution's shaders: the same maths written another way, which the
// grading metric must pass on every scene (the grader's README, "Metric") and no known mistake
// may be named on. The wrong rewrites are the catalogue beside this file; both are edits of the
// solution in the shape applyEdits() takes, never shipped.

/** { name, page, edits }: edits as [text in the solution, replacement], inside the shader tags. */
export const CORRECT_REWRITES = [
  {
    name: 'ok-phong-normalize',
    page: 'phong.html',
    edits: [
      ['vec3 l = toLight * inversesqrt(r2);', 'vec3 l = normalize(toLight);'],
      ['vec3 h = halfway2 > 1e-12 ? halfway * inversesqrt(halfway2) : n;', 'vec3 h = normalize(l + v);'],
    ],
  },
  { name: 'ok-env-manual-reflect', page: 'envMapping.html', edits: [['vec3 r = reflect(v, n);', 'vec3 r = v - 2.0 * dot(n, v) * n;']] },
  {
    name: 'ok-normal-columns',
    page: 'normalMapping.html',
    edits: [['normalize(tangentToView * nTangent)', 'normalize(nTangent.x * T + nTangent.y * B + nTangent.z * N)']],
  },
];
