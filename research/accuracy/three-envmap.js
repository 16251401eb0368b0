// three.js's own mirror, for envMapping.html's goal (the page within 1 LSB of three's
// built-in envMap material). As in the lesson test of envMapping against three.js: a MeshPhongMaterial
// that shows nothing but its environment (black diffuse and specular, no emissive, no lights in
// the scene, AddOperation with reflectivity 1, no tone mapping, linear output), with the page's
// CubeTexture. three reflects in world space; the view rotation is the identity at the default
// camera, where the two must agree. Both are drawn in the same page with the same sampler, so
// only the shaders differ.

import { pngBytes } from '../../infra/open-page.js';

/**
 * In the page: three's canvas snapshot and float colour target, then the lesson's material back.
 * @returns {Promise<{snapshot: Buffer, color: string, lights: number}>} color: base64 Float32 RGBA
 */
export async function renderThreeMirror(page) {
  const { snapshot, color, lights } = await page.evaluate(async () => {
    const { mesh, THREE, scene, uniforms } = window.lab;
    const lesson = mesh.material;
    const material = new THREE.MeshPhongMaterial({
      color: 0x000000,
      specular: 0x000000,
      shininess: 0,
      envMap: uniforms.environmentMap.value,
      combine: THREE.AddOperation,
      reflectivity: 1,
    });
    let count = 0;
    scene.traverse((o) => {
      if (o.isLight && o.visible) count++;
    });
    try {
      mesh.material = material;
      const shot = await window.lab.snapshot();
      // geometryPass's colour renders lab.scene with the mesh's material as it is now.
      const pass = await window.lab.geometryPass({ quantities: ['color'] });
      return { snapshot: shot, color: pass.data.color, lights: count };
    } finally {
      mesh.material = lesson;
      material.dispose();
      await window.lab.render();
    }
  });
  return { snapshot: pngBytes(snapshot), color, lights };
}
