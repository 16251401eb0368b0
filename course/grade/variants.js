// Correct rewrites of the solution's shaders, which the grading metric must pass on every scene
// (course/grade/README.md, "Metric"), and the hand-in zips the tests and benchmarks build from
// the solution. The wrong rewrites are the catalogue of known mistakes, course/mistakes/.
// tests/tools/grade.test.js and tests/tools/mistakes.test.js check them; research/bench/grading.js
// builds a class of hand-ins from both.
import { zipSync, strToU8 } from 'fflate';
import { formatReadme } from '../../lesson/readme.js';

export { applyEdits } from '../mistakes/edits.js';

/** The same maths written another way: { name, page, edits } (edits as course/mistakes/edits.js). */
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

/** The readme a hand-in of group `group` carries (lesson/readme.js's format). */
export const readmeFor = (group) =>
  formatReadme({ group, authors: [{ name: `Autor ${group}`, hours: '6' }], decisions: 'Ninguna.', sources: 'El guion.' });

/** Zip bytes of { name: text | bytes }, as the hand-in page builds them. */
export const zipFiles = (files) =>
  zipSync(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, typeof v === 'string' ? strToU8(v) : v])));
