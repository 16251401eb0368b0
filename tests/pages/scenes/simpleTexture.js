// simpleTexture.html, the reference lesson (handout, section 2): textures on the bundled meshes.
// The scenes of the simpleTexture page test, also drawn in Firefox by the engine tests' scene run.
const GRID = 'data/textures/uvgrid.png';

export const SCENES = [
  { name: 'earth-default', section: '§2 default view', params: {}, coldCheck: true },
  { name: 'earth-above-right', section: '§2 camera', params: { camera: '3,2,3.5' } },
  { name: 'earth-behind', section: '§2 camera', params: { camera: '-3,-1.5,-3.5' } },
  { name: 'cube-grid', section: '§2 mesh + texture', params: { mesh: 'cube', texture: GRID, camera: '2.5,2,3.5' } },
  { name: 'torus-grid', section: '§2 mesh + texture', params: { mesh: 'torus', texture: GRID, camera: '0,3,4' } },
  {
    name: 'teapot-generated-uvs',
    section: '§2 OBJ without UVs',
    params: { mesh: 'teapot', texture: GRID, camera: '1,1.5,3' },
    coldCheck: true,
  },
  // In wireframe the lesson material's back-face pass draws every edge again, at the lesson's
  // depth (lines are never culled), with a polygon offset, which OpenGL ES defines for polygons
  // only. SwiftShader decides the tie differently once the GPU process has drawn offset
  // triangles (any page's visible back faces: the teapot's, a cube seen from inside), so the
  // colour of each edge depends on what was drawn before, even in a fresh page. A browser of
  // its own gives the one history that repeats: nothing drawn before.
  {
    name: 'wireframe-normals',
    section: '§2 checkboxes',
    params: { mesh: 'cube', wireframe: 1, normals: 1, camera: '2.5,2,3.5' },
    fresh: 'browser',
  },
];
