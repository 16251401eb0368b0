// phong.html (handout, section 3): Blinn-Phong with Phong shading, reference screenshots.
// The scenes of the phong page test, also drawn in Firefox by the engine tests' scene run.
const EARTH = 'data/textures/earthmap1k.jpg';

export const SCENES = [
  { name: 'default', section: '§3 Figure 1 left', params: {}, coldCheck: true },
  { name: 'earth', section: '§3 Figure 1 right', params: { texture: EARTH } },
  { name: 'earth-above-left', section: '§3 camera', params: { texture: EARTH, camera: '-3,2.5,3' } },
  { name: 'earth-below-behind', section: '§3 camera', params: { texture: EARTH, camera: '2,-3,-3.5' } },
  { name: 'fix-lights-above-left', section: '§3 lights in view space', params: { texture: EARTH, camera: '-3,2.5,3', fixLights: 1 } },
  { name: 'cube', section: '§3 meshes', params: { mesh: 'cube', camera: '2.5,2,3.5' } },
  { name: 'torus', section: '§3 meshes', params: { mesh: 'torus', camera: '0,3,4' } },
  { name: 'bunny', section: '§3 meshes', params: { mesh: 'bunny', camera: '0,0.5,2.5' } },
  // One silhouette pixel (168, 230) is black among lit ones: its interpolated normal faces away
  // from both lights, so the sum is exactly 0 (checked by writing isnan(I) / I == 0 as colours),
  // not NaN.
  { name: 'teapot', section: '§3 meshes', params: { mesh: 'teapot', camera: '1,1.5,2.5' }, speckles: false },
  // Axes off: they lie in the plane (z = 0) and z-fight with it differently per rasteriser.
  { name: 'plane-close', section: '§3 meshes', params: { mesh: 'plane', camera: '0.5,0.4,1.6', texture: EARTH, axes: 0 } },
  { name: 'roughness-min', section: '§3 m = 65536', params: { roughness: -16 } },
  { name: 'roughness-max', section: '§3 m = 1', params: { roughness: 0 } },
  { name: 'exposure-min', section: '§3 exposure 2^10', params: { exposure: 10 } },
  { name: 'exposure-max', section: '§3 exposure 2^18', params: { exposure: 18, roughness: 0 } },
  { name: 'inside-back-faces', section: '§3 back faces', params: { mesh: 'cube', camera: '0,0,0.3' }, coldCheck: true },
];
