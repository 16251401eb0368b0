// normalMapping.html (handout, section 5): tangent-space normal map, reference screenshots.
// The scenes of the normalMapping page test, also drawn in Firefox by the engine tests' scene run.
export const SCENES = [
  { name: 'default', section: '§5 Figure 3 right', params: {}, coldCheck: true },
  { name: 'no-diffuse-normals', section: '§5 Figure 3 left', params: { texture: 'none', normals: 1, normalLength: 0.05 }, coldCheck: true },
  { name: 'above-left', section: '§5 camera', params: { camera: '-3,2.5,3' } },
  { name: 'behind', section: '§5 camera', params: { camera: '2,-1,-4.5' } },
  { name: 'fix-lights', section: '§5 lights in view space', params: { camera: '-3,2.5,3', fixLights: 1 } },
  { name: 'bumpiness-min', section: '§5 bumpiness 2^-4', params: { texture: 'none', bumpiness: -4 } },
  // At 16× the map's slopes tilt single texels away from both lights: real black pixels, not
  // NaN, so the speckle check cannot tell them apart here (the float-target sweep does).
  { name: 'bumpiness-max', section: '§5 bumpiness 2^4', params: { texture: 'none', bumpiness: 4 }, speckles: false },
  { name: 'roughness-min', section: '§5 m = 65536', params: { roughness: -16 } },
  { name: 'roughness-max-exposure-max', section: '§5 extremes', params: { roughness: 0, exposure: 18 } },
  { name: 'exposure-min', section: '§5 exposure 2^10', params: { exposure: 10 } },
  {
    name: 'torus-grid',
    section: '§5 tangents on another mesh',
    params: { mesh: 'torus', texture: 'data/textures/uvgrid.png', camera: '0,3,4' },
  },
  { name: 'cube', section: '§5 meshes', params: { mesh: 'cube', camera: '2.5,2,3.5' } },
  { name: 'bunny-generated-uvs', section: '§5 meshes without UVs get tangents too', params: { mesh: 'bunny', camera: '0,0.5,2.5' } },
  { name: 'teapot-generated-uvs', section: '§5 meshes', params: { mesh: 'teapot', camera: '1,1.5,2.5' } },
  // Axes off: they lie in the plane (z = 0) and z-fight with it differently per rasteriser.
  { name: 'plane-close', section: '§5 meshes', params: { mesh: 'plane', camera: '0.4,0.3,1.4', axes: 0 } },
  { name: 'normal-map-512', section: '§5 another normal map', params: { normalMap: 'data/textures/earthNormalMap_512.png' } },
];
