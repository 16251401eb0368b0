// The shared layer under the lesson pages: re-exports only.
export { startLab } from './lab.js';
export { KEYS, FOLDERS, parseSize } from './keys.js';
export { PARAMS, createSchema, parseParams, formatParams, uniformValue } from './params.js';
export { LIGHTS } from './material.js';
export { MESHES, TEXTURES, NORMAL_MAPS, CUBE_MAPS } from './assets.js';
