// The accuracy / speed variants of a lesson (the bench README): Gouraud instead of per-fragment
// shading, emulated mediump, pow(2.2) instead of exact sRGB, textures without mipmaps, and the
// sphere at other tessellations. Each is its own material next to the lesson's, built from the
// lesson's current sources, so the student's shader (lab.material) is never touched and
// switching a variant off shows the lesson again. Installed into a page by the research plugin;
// the bench builds the same materials through buildVariant().

import * as THREE from 'three';
import { isDefault } from './keys.js';
import { withStrictMath } from './strict-math.js';
import { meshFromObj } from '../../js/mesh.js';
import { copyCubeMap, release } from '../../js/assets.js';
import { gouraudShaders, withGamma22 } from './variant-shaders.js';
import { emulateFp16 } from './fp16-emulation.js';

export const SHADER_KEYS = ['shading', 'precision', 'srgb', 'mipmaps'];
const TEXTURE_UNIFORMS = ['diffuseTexture', 'normalMap', 'environmentMap'];

/** What a spec changes, as a short label for the stats readout and the bench ('gouraud+mediump'). */
export function describeSpec(spec) {
  const parts = SHADER_KEYS.filter((k) => spec[k] !== undefined && !isDefault(k, spec[k])).map((k) =>
    k === 'mipmaps' ? 'no mipmaps' : spec[k],
  );
  return parts.length ? parts.join('+') : 'lesson';
}

/**
 * A variant material of `lesson` (the page's ShaderMaterial). spec: { shading, precision, srgb,
 * mipmaps } with the URL's values; sources: { vertex, fragment }, the student's text;
 * strictMath: wrap as the page does. Uniform objects are shared with the lesson (the sliders and
 * lights move both), except texture uniforms when mipmaps are off: those hold a copy of the
 * lesson's texture without mipmaps, kept current by the returned sync() (`renderer` makes the
 * copy of a cube map, which lives only on the GPU).
 * @returns {{ material: THREE.ShaderMaterial, sync(): void, dispose(): void }}
 */
export function buildVariant(lesson, spec, { sources, strictMath = false, renderer = null }) {
  let { vertex: vertexShader, fragment: fragmentShader } = sources;
  if (spec.shading === 'gouraud') {
    if (!lesson.uniforms.lightPositions) throw new Error('variants: shading=gouraud needs a lit lesson (lightPositions)');
    ({ vertexShader, fragmentShader } = gouraudShaders(fragmentShader));
  }
  if (spec.srgb === 'gamma22') fragmentShader = withGamma22(fragmentShader);
  if (spec.precision === 'mediump') fragmentShader = emulateFp16(fragmentShader);
  const wrap = strictMath ? withStrictMath : (s) => s;

  const uniforms = { ...lesson.uniforms };
  const copies = new Map(); // uniform name -> { source, copy }
  const mipmapsOff = spec.mipmaps === false;
  function sync() {
    if (!mipmapsOff) return;
    for (const name of TEXTURE_UNIFORMS) {
      const source = lesson.uniforms[name]?.value;
      if (source === undefined || copies.get(name)?.source === source) continue;
      const old = copies.get(name);
      if (old && old.copy !== old.source) release(old.copy);
      const copy = source ? withoutMipmaps(source, renderer) : source;
      copies.set(name, { source, copy });
      uniforms[name] = { value: copy };
    }
  }
  const material = new THREE.ShaderMaterial({
    vertexShader: wrap(vertexShader),
    fragmentShader: wrap(fragmentShader),
    uniforms,
    defines: { ...lesson.defines },
    side: lesson.side,
  });
  material.name = `variant: ${describeSpec(spec)}`;
  sync();
  return {
    material,
    sync,
    dispose() {
      material.dispose();
      for (const { source, copy } of copies.values()) if (copy !== source) release(copy);
    },
  };
}

/**
 * A copy of an image texture sampled without mipmaps (minFilter LinearFilter), for mipmaps=0:
 * it shares the image, gets its own GPU texture, and leaves the lesson's mipmapped one as it
 * was. Data textures (the 1x1 stand-ins) have none to remove. The page's cube map is a render
 * target's texture (copyCubeMap's) with no image to share: `renderer` copies its level 0 again.
 */
export function withoutMipmaps(texture, renderer) {
  if (texture.isDataTexture || !texture.generateMipmaps) return texture;
  if (texture.isRenderTargetTexture) {
    if (!renderer) throw new Error("variants: mipmaps=0 on a cube map needs the renderer (buildVariant's renderer option)");
    const copy = copyCubeMap(renderer, texture, { mipmaps: false });
    copy.name = `${texture.name} (no mipmaps)`;
    return copy;
  }
  const copy = texture.clone();
  copy.generateMipmaps = false;
  copy.minFilter = THREE.LinearFilter;
  copy.name = `${texture.name} (no mipmaps)`;
  copy.needsUpdate = true;
  return copy;
}

// OBJ numbers as the data tool writes them (6 decimals), so sphereSegments=64 goes through
// exactly the bytes of the bundled data/meshes/sphere.obj (three's SphereGeometry(1, 64, 32)).
const formatNumber = (n) => String(Number(n.toFixed(6)) || 0);

/** OBJ text of three's SphereGeometry(1, segments, segments / 2). */
export function sphereObj(segments) {
  const geometry = new THREE.SphereGeometry(1, segments, segments / 2);
  const lines = [`# three.js r${THREE.REVISION} SphereGeometry(1, ${segments}, ${segments / 2}) (research/page/variants.js)`];
  const { position, uv, normal } = geometry.attributes;
  for (const [tag, attribute] of [
    ['v', position],
    ['vt', uv],
    ['vn', normal],
  ]) {
    for (let i = 0; i < attribute.count; i++) {
      lines.push(
        `${tag} ${Array.from(attribute.array.slice(i * attribute.itemSize, (i + 1) * attribute.itemSize), formatNumber).join(' ')}`,
      );
    }
  }
  const index = geometry.index.array;
  for (let i = 0; i < index.length; i += 3) {
    lines.push(`f ${[index[i], index[i + 1], index[i + 2]].map((k) => `${k + 1}/${k + 1}/${k + 1}`).join(' ')}`);
  }
  geometry.dispose();
  return `${lines.join('\n')}\n`;
}

/** The sphere at `segments` x segments/2 through the page's own mesh pipeline (meshFromObj). */
export function sphereMesh(segments, { tangents = false } = {}) {
  const { geometry, info } = meshFromObj(sphereObj(segments), { tangents });
  const name = `sphere ${segments}×${segments / 2}`;
  geometry.name = name;
  return { geometry, info: { ...info, name } };
}
