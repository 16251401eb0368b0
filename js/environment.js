// "Show environment": the cube map drawn behind the mesh, fixed to the camera like the lesson's
// reflection (handout, section 4: the environment stays put while the object turns), so a
// student sees what the mirror reflects. A full-screen triangle pair at the far plane whose
// view-space direction looks the cube map up as the mirror does, plainly: the layer's cube map
// is already in three.js's orientation (the loader's copyCubeMap puts it there).

import * as THREE from 'three';

const vertexShader = /* glsl */ `
uniform mat4 inverseProjection;
varying vec3 vDirection;  // view space, from the camera through this pixel
void main() {
  vec4 far = inverseProjection * vec4(position.xy, 1.0, 1.0);
  vDirection = far.xyz / far.w;
  gl_Position = vec4(position.xy, 1.0, 1.0);
}`;

const fragmentShader = /* glsl */ `
uniform samplerCube environmentMap;
varying vec3 vDirection;
void main() {
  gl_FragColor = vec4(textureCube(environmentMap, normalize(vDirection)).rgb, 1.0);
}`;

export function createEnvironmentBackground(camera) {
  const material = new THREE.ShaderMaterial({
    vertexShader,
    fragmentShader,
    uniforms: { environmentMap: { value: null }, inverseProjection: { value: camera.projectionMatrixInverse } },
    depthTest: false,
    depthWrite: false,
  });
  const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
  quad.frustumCulled = false;
  quad.renderOrder = -1;
  quad.visible = false;
  return {
    object: quad,
    /** Shows `texture` (the layer's cube map) or hides the background when null or when show is off. */
    update(texture, show) {
      material.uniforms.environmentMap.value = texture;
      quad.visible = Boolean(show && texture);
    },
  };
}
