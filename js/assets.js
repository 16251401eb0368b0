// Loading meshes, textures and cube maps, from the bundled data/ folder or from a student's file.
// Textures are left undecoded (NoColorSpace): the lessons' shaders call from_sRGB themselves
// (handout, section 3 note), so three.js must not decode them a second time.

import * as THREE from 'three';
import { meshFromObj } from './mesh.js';

export const MESHES = ['sphere', 'cube', 'torus', 'plane', 'bunny', 'teapot'];
export const TEXTURES = ['data/textures/earthmap1k.jpg', 'data/textures/uvgrid.png'];
export const NORMAL_MAPS = ['data/textures/earthNormalMap_1k.png', 'data/textures/earthNormalMap_512.png'];
export const CUBE_MAPS = ['data/textures/Interior'];
const CUBE_FACES = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'];

// Bundled files are loaded once per page and kept: lab.reset() walks scene after scene (the
// grader's render workers, the page tests), and parsing the bunny and teapot again, or decoding
// the 1k earth texture again, dominated the grading of a hand-in (bench RESULTS, "Kept assets").
// A student's dropped file is never kept: dropping a new version of it must show the new one.
const kept = new Map(); // 'kind url options' -> Promise of the asset
const shared = new WeakSet(); // assets handed out from `kept`: release() leaves them alone

function keep(key, load) {
  if (!kept.has(key)) {
    const promise = load().then((asset) => {
      shared.add(asset.geometry ?? asset);
      return asset;
    });
    // A failed load is forgotten, so fixing the file and choosing it again tries again.
    promise.catch(() => kept.delete(key));
    kept.set(key, promise);
  }
  return kept.get(key);
}

/** Frees a geometry or texture taken off the mesh, unless it is a kept bundled asset. */
export function release(asset) {
  // A copied cube map's texture belongs to its render target, which holds the framebuffers.
  if (asset && !shared.has(asset)) (asset.renderTarget ?? asset).dispose();
}

/** A bundled mesh name ('sphere') or a path ('data/meshes/x.obj') to a URL. */
export function meshUrl(mesh) {
  return MESHES.includes(mesh) ? `data/meshes/${mesh}.obj` : mesh;
}

/** File name at the end of a path or URL, for messages and texture names. */
export function fileName(path) {
  return decodeURIComponent(String(path).split(/[\\/]/).pop());
}

/** A 1×1 texture of one colour. */
export function solidTexture([r, g, b], name = 'none') {
  const texture = new THREE.DataTexture(new Uint8Array([r, g, b, 255]), 1, 1);
  texture.colorSpace = THREE.NoColorSpace;
  texture.name = name;
  texture.needsUpdate = true;
  return texture;
}

// The stand-ins when no file is chosen, kept like the bundled files.
// Handout section 2: with no texture chosen the mesh shows a light grey (#cccccc).
export const defaultDiffuse = () => keep('solid diffuse', async () => solidTexture([204, 204, 204]));
// A flat tangent-space normal (0, 0, 1) encoded as 0.5 + n / 2.
export const flatNormalMap = () => keep('solid normal', async () => solidTexture([128, 128, 255]));

async function readText(source) {
  if (source instanceof Blob) return source.text();
  const response = await fetch(source);
  if (!response.ok) throw new Error(`HTTP ${response.status} for ${source}`);
  return response.text();
}

async function parseMesh(source, options) {
  const name = source instanceof Blob ? source.name : fileName(source);
  const text = await readText(source);
  const { geometry, info } = meshFromObj(text, options);
  geometry.name = name;
  return { geometry, info: { ...info, name } };
}

/**
 * Loads an OBJ from a URL (kept: the same geometry every time) or a File; rejects with a
 * message naming the file. options: meshFromObj's options.
 */
export async function loadMesh(source, options = {}) {
  if (source instanceof Blob) return parseMesh(source, options);
  const { geometry, info } = await keep(`mesh ${source} ${JSON.stringify(options)}`, () => parseMesh(source, options));
  return { geometry, info: { ...info } };
}

/** Loads an image texture from a URL (kept) or a File; its `name` is the file name. */
export function loadTexture(source) {
  return source instanceof Blob ? decodeTexture(source) : keep(`texture ${source}`, () => decodeTexture(source));
}

function decodeTexture(source) {
  const isFile = source instanceof Blob;
  const url = isFile ? URL.createObjectURL(source) : source;
  const name = isFile ? source.name : fileName(source);
  return new Promise((resolve, reject) => {
    new THREE.TextureLoader().load(
      url,
      (texture) => {
        if (isFile) URL.revokeObjectURL(url);
        texture.colorSpace = THREE.NoColorSpace;
        texture.name = name;
        // The sphere's seam sits at u = 0/1: repeat so bilinear filtering wraps across it.
        texture.wrapS = THREE.RepeatWrapping;
        resolve(texture);
      },
      undefined,
      () => {
        if (isFile) URL.revokeObjectURL(url);
        reject(new Error(name));
      },
    );
  });
}

/**
 * Loads a six-face cube map (kept) from a folder holding posx.jpg … negz.jpg, copied by
 * `renderer` into the texture the lesson samples (copyCubeMap).
 */
export function loadCubeMap(folder, renderer) {
  return keep(`cube ${folder}`, async () => {
    const faces = await decodeCubeMap(folder);
    const texture = copyCubeMap(renderer, faces);
    texture.name = faces.name;
    faces.dispose(); // its GPU copy was only the source of this one
    return texture;
  });
}

function decodeCubeMap(folder) {
  return new Promise((resolve, reject) => {
    new THREE.CubeTextureLoader().setPath(`${folder.replace(/\/$/, '')}/`).load(
      CUBE_FACES.map((face) => `${face}.jpg`),
      (texture) => {
        texture.colorSpace = THREE.NoColorSpace;
        texture.name = fileName(folder);
        resolve(texture);
      },
      undefined,
      () => reject(new Error(fileName(folder))),
    );
  });
}

/**
 * `source` (a cube texture) copied into a new WebGLCubeRenderTarget of the same face size;
 * returns its texture (`texture.renderTarget` is the target: release() disposes it).
 *
 * Why: cube-map files follow the RenderMan/OpenGL convention, which looks at the cube from
 * outside, and three.js mirrors x whenever it samples an image CubeTexture (the x flip put in
 * envMapRotation by WebGLMaterials.js and in backgroundRotation by WebGLBackground.js), but not
 * a render target's cube texture (the note in WebGLCubeRenderTarget.js). Drawn as a background
 * by a CubeCamera, the faces land in the target in three.js's own orientation, so the handout's
 * plain lookup of the reflection vector, textureCube(environmentMap, r) (section 4), sees what
 * three.js's mirrors and backgrounds see. The source is sampled NEAREST and each target texel's centre looks at the
 * centre of one source texel (same size, 90-degree faces), so the copy moves texels unchanged;
 * then the target builds its mipmaps as the loaded texture did (LinearMipmapLinear).
 * `mipmaps: false` gives a copy without them (the research variant mipmaps=0); a source
 * already on the GPU keeps its filters there, but at the centre of a texel, at the size of the
 * level it copies, linear filtering reads that texel alone.
 */
export function copyCubeMap(renderer, source, { mipmaps = true } = {}) {
  const size = source.image[0].width;
  const target = new THREE.WebGLCubeRenderTarget(size, {
    type: THREE.UnsignedByteType,
    colorSpace: THREE.NoColorSpace,
    generateMipmaps: mipmaps,
    minFilter: mipmaps ? THREE.LinearMipmapLinearFilter : THREE.LinearFilter,
    magFilter: THREE.LinearFilter,
    depthBuffer: false,
  });
  const filters = [source.minFilter, source.magFilter];
  source.minFilter = THREE.NearestFilter;
  source.magFilter = THREE.NearestFilter;
  const scene = new THREE.Scene();
  scene.background = source;
  new THREE.CubeCamera(0.1, 10, target).update(renderer, scene);
  [source.minFilter, source.magFilter] = filters;
  return target.texture;
}
