// Rewrites of the solution's shaders that the grading metric was tuned on (course/grade/README.md,
// "Metric"): wrong ones, each with the scenes of tests/tools/grade.test.js's two-scene set it
// must fail, and correct ones that must pass every scene. tests/tools/grade.test.js checks them;
// research/bench/grading.js builds a class of hand-ins from them.
import { zipSync, strToU8 } from 'fflate';
import { formatReadme } from '../../handin/readme.js';

// Each edit is [text in the solution, replacement]; a missing text is an error (applyEdits), so
// a change to the lesson pages cannot silently turn a variant into the solution.
export const VARIANTS = [
  { name: 'phong-no-inverse-square', page: 'phong.html', fails: ['default', 'side-light'], edits: [[' * lightColors[i] * nDotL / r2;', ' * lightColors[i] * nDotL;']] },
  { name: 'phong-no-ndotl-on-specular', page: 'phong.html', fails: ['side-light'], edits: [['I += (cDiff + cSpec * pow(nDotH, m)) * lightColors[i] * nDotL / r2;', 'I += (cDiff * nDotL + cSpec * pow(nDotH, m)) * lightColors[i] / r2;']] },
  {
    name: 'phong-world-space', page: 'phong.html', fails: ['side-light'], edits: [
      ['vPosition = viewPosition.xyz;', 'vPosition = (modelMatrix * vec4(position, 1.0)).xyz;'],
      ['vNormal = normalMatrix * normal;', 'vNormal = mat3(modelMatrix) * normal;'],
      ['vec3 v = normalize(-vPosition);', 'vec3 v = normalize(cameraPosition - vPosition);'],
    ],
  },
  { name: 'env-v-reversed', page: 'envMapping.html', fails: ['default', 'above'], edits: [['vec3 v = normalize(vPosition);', 'vec3 v = normalize(-vPosition);']] },
  { name: 'env-not-mirrored', page: 'envMapping.html', fails: ['default', 'above'], edits: [['textureCube(environmentMap, vec3(-r.x, r.y, r.z))', 'textureCube(environmentMap, r)']] },
  { name: 'normal-no-green-flip', page: 'normalMapping.html', fails: ['bumpiness-max'], edits: [['nTangent.y = -nTangent.y;', '']] },
  { name: 'normal-bumpiness-ignored', page: 'normalMapping.html', fails: ['bumpiness-max'], edits: [['nTangent.xy *= bumpiness;', '']] },
  { name: 'normal-diffuse-decoded-twice', page: 'normalMapping.html', fails: ['default', 'bumpiness-max'], edits: [['from_sRGB(texture2D(diffuseTexture, vUv).rgb)', 'from_sRGB(from_sRGB(texture2D(diffuseTexture, vUv).rgb))']] },
  // Correct rewrites: the metric must not punish a different way of writing the same maths.
  {
    name: 'ok-phong-normalize', page: 'phong.html', fails: [], edits: [
      ['vec3 l = toLight * inversesqrt(r2);', 'vec3 l = normalize(toLight);'],
      ['vec3 h = halfway2 > 1e-12 ? halfway * inversesqrt(halfway2) : n;', 'vec3 h = normalize(l + v);'],
    ],
  },
  { name: 'ok-env-manual-reflect', page: 'envMapping.html', fails: [], edits: [['vec3 r = reflect(v, n);', 'vec3 r = v - 2.0 * dot(n, v) * n;']] },
  { name: 'ok-normal-columns', page: 'normalMapping.html', fails: [], edits: [['normalize(tangentToView * nTangent)', 'normalize(nTangent.x * T + nTangent.y * B + nTangent.z * N)']] },
];

/** `text` with `edits` made; throws naming `what` when a text to replace is not there. */
export function applyEdits(text, edits, what) {
  let out = text;
  for (const [from, to] of edits) {
    if (!out.includes(from)) throw new Error(`course/grade/variants.js: ${what}: "${from}" is no longer in the page; update the variant`);
    out = out.split(from).join(to);
  }
  return out;
}

/** The readme a hand-in of group `group` carries (handin/readme.js's format). */
export const readmeFor = (group) => formatReadme({ group, authors: [{ name: `Autor ${group}`, hours: '6' }], decisions: 'Ninguna.', sources: 'El guion.' });

/** Zip bytes of { name: text | bytes }, as the hand-in page builds them. */
export const zipFiles = (files) => zipSync(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, typeof v === 'string' ? strToU8(v) : v])));
