// The scenes `npm run accuracy` measures: each page's default state, and
// where the default minifies its textures everywhere, one that magnifies them, so the bilinear
// part of the model is checked on its own. Axes are hidden: the helper lines are not the lesson's
// shading. The canvas is fixed at `size` (512x512, as tests/pages).

export const ACCURACY_SCENES = [
  { page: 'phong', name: 'default', params: {}, about: 'sphere, no texture (#cccccc), default camera' },
  { page: 'phong', name: 'earth', params: { texture: 'data/textures/earthmap1k.jpg' }, about: 'earth texture, minified about 2x' },
  { page: 'normalMapping', name: 'default', params: {}, about: 'earth texture and normal map on the sphere, default camera' },
  { page: 'normalMapping', name: 'close', params: { camera: '0.5,0.3,1.5' }, about: 'camera near the surface: both maps magnified' },
  { page: 'envMapping', name: 'default', params: {}, about: 'the Interior cube map on the sphere, default camera' },
  { page: 'envMapping', name: 'teapot', params: { mesh: 'teapot' }, about: 'the teapot (generated normals), default camera' },
];

// Goals: the page's shader output within 1 LSB of the reference at every pixel and
// 0.1 LSB on average for phong and normalMapping's default scenes, and envMapping within 1 LSB of
// three's own envMap material.
export const GOALS = { maxLsb: 1, meanLsb: 0.1 };
