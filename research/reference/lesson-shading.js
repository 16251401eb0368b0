// Each lesson's fragment, in float64, from the varyings the GPU interpolated (the geometry pass):
// what one covered pixel of a page should show, as display values in [0, 1].
//
// Only the terms of the handout's equations (the accuracy README says why):
// - simpleTexture (handout §2): the diffuse texel as stored, no decoding.
// - phong (§3): to_sRGB(exposure * sum (1/r^2)(c_diff + (n.h)^m) I_light (n.l)), c_diff the
//   texel through from_sRGB; no ambient, no shadows, no energy normalisation.
// - envMapping (§4): the cube-map texel along r = reflect(v, n), v from the camera to the
//   point, looked up as it is: the page's cube map is in three.js's orientation (the layer's
//   copyCubeMap copies the files into it; loadCubeMap gives the same faces).
// - normalMapping (§5): the §3 sum with n = normalize([T B N] n_t), n_t = texel - 0.5 with y
//   negated (DirectX map) and x, y times bumpiness.
//
// Where the handout leaves a vector undefined the reference decides, and says so:
// - an interpolated normal (tangent, bitangent) that is exactly zero cannot be normalised: the
//   triangle's own normal from the position differences stands in (tangent: dP/dx; bitangent:
//   N x T), the same geometric choice the pages' solutions make;
// - a light at distance 0 or behind the surface adds nothing (blinnPhong).

import { blinnPhong } from './blinn-phong.js';
import { srgbEncode3, srgbDecode3 } from './color.js';
import { decodeNormalDirectX, tangentToView } from './normal-map.js';
import { cross, dot, normalize, scale, sub } from './vec3.js';

const usable = (a) => a && dot(a, a) > 0 && Number.isFinite(dot(a, a));

/** The unit normal: the interpolated one, or the triangle's where it vanished (or null). */
function unitNormal(frag) {
  if (usable(frag.n)) return normalize(frag.n);
  const face = frag.dpdx && frag.dpdy ? cross(frag.dpdx, frag.dpdy) : null;
  return usable(face) ? normalize(face) : null;
}

function unitTangentFrame(frag) {
  const N = unitNormal(frag);
  if (!N) return null;
  const T = usable(frag.T) ? normalize(frag.T) : usable(frag.dpdx) ? normalize(frag.dpdx) : null;
  if (!T) return null;
  const B = usable(frag.B) ? normalize(frag.B) : cross(N, T);
  return usable(B) ? { T, B, N } : null;
}

/** §5: the view-space normal from the map's texel (bilinear, [0, 1]) and the frame. */
export function mappedNormal(frame, texel, bumpiness) {
  let nTangent;
  try {
    nTangent = decodeNormalDirectX(
      texel.map((x) => 255 * x),
      bumpiness,
    );
  } catch {
    return frame.N; // texel exactly 0.5 in every channel: no direction stored, keep N
  }
  return tangentToView(frame, nTangent);
}

function lit(frag, scene, n) {
  const cDiff = srgbDecode3(frag.texture2D('diffuse', frag.uv));
  return srgbEncode3(blinnPhong({ p: frag.p, n, cDiff, lights: scene.lights, roughness: scene.roughness, exposure: scene.exposure }));
}

/**
 * Per lesson: (frag, scene) -> display [r, g, b] in [0, 1], or null where the pixel's inputs
 * leave the handout's equation without a value (no usable normal at all).
 * frag: { p, n, uv, T?, B?, dpdx?, dpdy? } view space, plus the lookups texture2D(name, uv)
 * and textureCube(name, direction) (rgb in [0, 1]; name 'diffuse', 'normalMap' or 'envMap'),
 * which the page reference supplies with the filtering it models; scene: { lights (view
 * space), exposure, roughness, bumpiness (uniform values) }.
 */
export const LESSON_SHADERS = {
  simpleTexture: (frag) => frag.texture2D('diffuse', frag.uv),
  phong: (frag, scene) => {
    const n = unitNormal(frag);
    return n ? lit(frag, scene, n) : null;
  },
  normalMapping: (frag, scene) => {
    const frame = unitTangentFrame(frag);
    if (!frame) return null;
    const texel = frag.texture2D('normalMap', frag.uv);
    return lit(frag, scene, mappedNormal(frame, texel, scene.bumpiness));
  },
  envMapping: (frag) => {
    const d = mirrorLookup(frag);
    return d ? frag.textureCube('envMap', d) : null;
  },
};

/** §4: the cube-map direction of the mirror, r = reflect(v, n) (or null). */
export function mirrorLookup(frag) {
  const n = unitNormal(frag);
  if (!n) return null;
  const v = normalize(frag.p); // camera (view-space origin) -> point, as reflect() wants it
  return sub(v, scale(n, 2 * dot(n, v)));
}

/**
 * Per lesson: frag -> its texture lookups in the order the shader makes them, [name, coordinates]
 * (the page reference evaluates them at the quad's other pixels for the level of detail). The
 * shaders above take the same coordinates, through the same functions.
 */
export const LESSON_LOOKUPS = {
  simpleTexture: (frag) => [['diffuse', frag.uv]],
  phong: (frag) => [['diffuse', frag.uv]],
  normalMapping: (frag) => [
    ['normalMap', frag.uv],
    ['diffuse', frag.uv],
  ],
  envMapping: (frag) => {
    const d = mirrorLookup(frag);
    return d ? [['envMap', d]] : [];
  },
};

/** The inputs each lesson reads from the geometry pass. */
export const LESSON_QUANTITIES = {
  simpleTexture: ['position', 'uv'],
  phong: ['position', 'normal', 'uv'],
  envMapping: ['position', 'normal'],
  normalMapping: ['position', 'normal', 'uv', 'tangent', 'bitangent'],
};

/** The varyings each lesson's texture coordinates depend on (the page reference's lanes). */
export const LESSON_DERIVATIVES = {
  simpleTexture: ['uv'],
  phong: ['uv'],
  envMapping: ['position', 'normal'],
  normalMapping: ['uv'],
};
