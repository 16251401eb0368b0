// envMapping.html (handout, section 4): reflection of the cube map, reference screenshots.
// The scenes of the envMapping page test, also drawn in Firefox by the engine tests' scene run.
export const SCENES = [
  { name: 'default', section: '§4 Figure 2', params: {}, coldCheck: true },
  { name: 'above-right', section: '§4 environment fixed to the camera', params: { camera: '3,2.5,3' } },
  { name: 'behind', section: '§4 environment fixed to the camera', params: { camera: '-2,-1,-4.5' } },
  { name: 'teapot', section: '§4 meshes', params: { mesh: 'teapot', camera: '1,1.5,2.5' } },
  { name: 'bunny', section: '§4 meshes', params: { mesh: 'bunny', camera: '0,0.5,2.5' } },
  { name: 'cube', section: '§4 meshes', params: { mesh: 'cube', camera: '2.5,2,3.5' } },
  { name: 'plane', section: '§4 meshes', params: { mesh: 'plane', camera: '0.6,0.5,1.8' } },
  {
    name: 'torus-show-environment',
    section: '§4 what is reflected',
    params: { mesh: 'torus', showEnvironment: 1, camera: '0,2,4' },
    coldCheck: true,
  },
  { name: 'exposure-ignored', section: '§4 exposure has no effect', params: { exposure: 18 } },
];
