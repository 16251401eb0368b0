// What a lesson page has set up, read from window.lab, turned into the reference's scene
// (as LESSON_SHADERS take it): uniforms, view-space lights and the images, either the
// texels the GPU holds (readPageTextures) or the page's files decoded in Node.
//
// Uniform values reach the GPU as float32 (WebGL uniform*fv), so they are rounded with
// Math.fround here: the reference models the scene the shader was given, not the float64
// numbers the page computed on the way (a light's view-space position, for one).

import path from 'node:path';
import { loadImage, solidImage } from '../reference/texture.js';
import { loadCubeMap, FACES } from '../reference/cube-map.js';

// The pages' stand-ins when no file is chosen (the layer's defaultDiffuse, flatNormalMap):
// #cccccc and a flat normal.
const NONE = { texture: [204, 204, 204], normalMap: [128, 128, 255] };

/** In the page (after a frame): the lesson, its state and the uniforms as plain JSON. */
export function readPageState(page) {
  return page.evaluate(() => {
    const { uniforms, state, lesson, camera } = window.lab;
    const vectors = (u) => u?.value.map((v) => v.toArray()) ?? null;
    const size = (u) => (u?.value?.image ? { width: u.value.image.width, height: u.value.image.height } : null);
    // Whether a texture is sampled through its mip levels (three's default LinearMipmapLinear)
    // or at level 0 only (LinearFilter, e.g. a variant that turns mipmaps off).
    const mipmapped = (u) => (u?.value ? u.value.minFilter === window.lab.THREE.LinearMipmapLinearFilter : null);
    const filters = (u) => (u?.value ? [u.value.minFilter, u.value.magFilter] : null);
    return {
      lesson,
      state,
      uniforms: {
        exposure: uniforms.exposure?.value ?? null,
        roughness: uniforms.roughness?.value ?? null,
        bumpiness: uniforms.bumpiness?.value ?? null,
        lightPositions: vectors(uniforms.lightPositions),
        lightColors: vectors(uniforms.lightColors),
      },
      textureSizes: { texture: size(uniforms.diffuseTexture), normalMap: size(uniforms.normalMap) },
      mipmapped: {
        diffuse: mipmapped(uniforms.diffuseTexture),
        normalMap: mipmapped(uniforms.normalMap),
        envMap: mipmapped(uniforms.environmentMap),
      },
      filters: {
        diffuse: filters(uniforms.diffuseTexture),
        normalMap: filters(uniforms.normalMap),
        envMap: filters(uniforms.environmentMap),
      },
      camera: { position: camera.position.toArray(), fov: camera.fov, aspect: camera.aspect },
    };
  });
}

const cache = new Map();
function cached(key, load) {
  if (!cache.has(key)) cache.set(key, load());
  return cache.get(key);
}

function image(root, key, value, expected) {
  if (value === 'none') return solidImage(NONE[key]);
  const img = cached(`2d:${value}`, () => loadImage(path.join(root, value)));
  if (expected && (expected.width !== img.width || expected.height !== img.height)) {
    throw new Error(
      `accuracy/page-state: ${value} is ${img.width}x${img.height} in Node but ${expected.width}x${expected.height} in the page`,
    );
  }
  return img;
}

// Uniform -> the scene's image name (as LESSON_SHADERS look it up).
const TEXTURE_UNIFORMS = { diffuseTexture: 'diffuse', normalMap: 'normalMap', environmentMap: 'envMap' };

/**
 * In the page: level 0 of each texture as the GPU holds it (the research page's
 * textureTexels), as images. JPEG decoders differ by a few levels (the standard bounds the IDCT
 * error only, ITU-T T.81 annex A.3.3 / ISO 10918-2, and leaves chroma upsampling open): jpeg-js
 * and Chromium's libjpeg-turbo disagree on the earth texture (the accuracy README has the figures).
 */
export async function readPageTextures(page) {
  const raw = await page.evaluate(async (names) => {
    const module = await import('/research/page/texture-texels.js');
    const out = {};
    for (const name of names) if (window.lab.uniforms[name]?.value) out[name] = module.textureTexels(window.lab, name);
    return out;
  }, Object.keys(TEXTURE_UNIFORMS));
  const image = ({ width, height, data }) => ({ width, height, data: new Uint8Array(Buffer.from(data, 'base64')) });
  const images = {};
  for (const [uniform, value] of Object.entries(raw)) {
    images[TEXTURE_UNIFORMS[uniform]] = value.faces
      ? Object.fromEntries(FACES.map((face, i) => [face, image(value.faces[i])]))
      : image(value);
  }
  return images;
}

/**
 * The reference's scene for a page state (readPageState's result). Images: `texels` from
 * readPageTextures when given, else the state's files decoded in Node from `root`.
 */
export function sceneFromState({ state, uniforms, textureSizes, mipmapped = {}, filters = {} }, { root, texels = null }) {
  const f = (x) => (x === null ? null : Math.fround(x));
  const lights = (uniforms.lightPositions ?? []).map((position, i) => ({
    position: position.map(f),
    color: uniforms.lightColors[i].map(f),
  }));
  const fromFiles = {
    diffuse: textureSizes.texture ? image(root, 'texture', state.texture, textureSizes.texture) : null,
    normalMap: textureSizes.normalMap ? image(root, 'normalMap', state.normalMap, textureSizes.normalMap) : null,
    envMap:
      state.envMap && state.envMap !== 'none' ? cached(`cube:${state.envMap}`, () => loadCubeMap(path.join(root, state.envMap))) : null,
  };
  const images = texels ? { diffuse: null, normalMap: null, envMap: null, ...texels } : fromFiles;
  for (const [name, image] of Object.entries(images)) {
    if (!image) continue;
    checkFilters(name, filters[name], image.posx ?? image);
    // The sampler's mipmapping, beside the texels (renderReference reads it per lookup).
    images[name] = { ...image, mipmapped: mipmapped[name] !== false };
  }
  return { lights, exposure: f(uniforms.exposure), roughness: f(uniforms.roughness), bumpiness: f(uniforms.bumpiness), ...images };
}

// three's filter constants (its constants module, r187): the two minifying filters the reference
// models, and LinearFilter for magnification. A 1x1 texture (the stand-ins for "none", a
// NearestFilter DataTexture) reads its one texel whatever the filter.
const LINEAR = 1006,
  LINEAR_MIPMAP_LINEAR = 1008;
function checkFilters(name, pair, { width, height }) {
  if (!pair || width * height === 1) return;
  const [min, mag] = pair;
  if (![LINEAR, LINEAR_MIPMAP_LINEAR].includes(min) || mag !== LINEAR) {
    throw new Error(
      `accuracy/page-state: the '${name}' texture samples with filters ${min}/${mag}; the reference models LinearMipmapLinear or Linear minification with Linear magnification`,
    );
  }
}
