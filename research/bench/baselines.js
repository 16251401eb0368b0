// The bench's baselines: three.js's own materials doing each lesson's job on
// the same mesh, lights and camera. Runs in the page (the bench's in-page module imports it).
//
// The parameters make three's shading equal the handout's where three allows it (r187 sources:
// ShaderChunk/lights_pars_begin, bsdfs, lights_phong_pars_fragment):
// - diffuse: three's BRDF_Lambert is c_diff / pi and a point light gives color * intensity *
//   1 / d^decay; with decay 2 and intensity = pi * exposure the handout's
//   exposure * c_diff * I_light (n.l) / r^2 comes out exactly;
// - specular: three's BRDF_BlinnPhong is F * (m / 2 + 1) / (4 pi) * (n.h)^m, F = Schlick with
//   f0 = the specular colour; f0 = 4 / (m / 2 + 1) makes it the handout's (n.h)^m up to Schlick's
//   (1 - f0) 2^(...) term, under 1% where the highlight is (v.h near 1);
// - c_diff: the same image, uploaded as sRGB so the sampler decodes it (three's way), and the
//   output encoded to sRGB by three (outputColorSpace), instead of from_sRGB / to_sRGB in GLSL.
// envMapping: the cube map as the lesson reads it (no decoding, linear output), a render target's
// texture (the layer's copyCubeMap), which three samples without a flip, as the lesson does.
// MeshPhongMaterial reflects per fragment; MeshBasicMaterial computes the reflection vector per
// vertex (envmap_pars_vertex: no ENV_WORLDPOS).

export const BASELINES = {
  phong: [{ id: 'three-phong', label: 'baseline: three.js MeshPhongMaterial, 2 point lights' }],
  normalMapping: [{ id: 'three-phong-normalmap', label: 'baseline: three.js MeshPhongMaterial + normalMap, 2 point lights' }],
  envMapping: [
    { id: 'three-phong-env', label: 'baseline: three.js MeshPhongMaterial (black, envMap, AddOperation), per fragment' },
    { id: 'three-basic-env', label: 'baseline: three.js MeshBasicMaterial({ envMap }), per vertex' },
  ],
};

/** three's point lights for the lesson's lights (the lesson material's LIGHTS), added to `scene`. */
export function addPointLights(THREE, scene, lights, exposure) {
  return lights.map(({ position, color }) => {
    const light = new THREE.PointLight(new THREE.Color().setRGB(...color, THREE.LinearSRGBColorSpace), Math.PI * exposure, 0, 2);
    light.position.fromArray(position);
    scene.add(light);
    return light;
  });
}

function srgbCopy(THREE, texture) {
  if (!texture) return null;
  const copy = texture.clone();
  copy.colorSpace = THREE.SRGBColorSpace;
  copy.needsUpdate = true;
  return copy;
}

/**
 * One baseline material. uniforms: the lesson material's uniforms (textures and slider values
 * are read from them once, at build time).
 * @returns {{ material: THREE.Material, outputColorSpace: string }}
 */
export function buildBaseline(THREE, id, uniforms) {
  const m = uniforms.roughness ? 1 / uniforms.roughness.value : 1;
  const f0 = 4 / (m / 2 + 1);
  const phong = () =>
    new THREE.MeshPhongMaterial({
      map: srgbCopy(THREE, uniforms.diffuseTexture?.value),
      shininess: m,
      specular: new THREE.Color().setRGB(f0, f0, f0, THREE.LinearSRGBColorSpace),
    });
  switch (id) {
    case 'three-phong':
      return { material: phong(), outputColorSpace: THREE.SRGBColorSpace };
    case 'three-phong-normalmap': {
      const material = phong();
      material.normalMap = uniforms.normalMap.value;
      // DirectX maps store green down: three flips y with a negative normalScale (its docs).
      const b = uniforms.bumpiness?.value ?? 1;
      material.normalScale = new THREE.Vector2(b, -b);
      return { material, outputColorSpace: THREE.SRGBColorSpace };
    }
    case 'three-phong-env':
      return {
        material: new THREE.MeshPhongMaterial({
          color: 0x000000,
          specular: 0x000000,
          envMap: uniforms.environmentMap.value,
          combine: THREE.AddOperation,
          reflectivity: 1,
        }),
        outputColorSpace: THREE.LinearSRGBColorSpace,
      };
    case 'three-basic-env':
      return {
        material: new THREE.MeshBasicMaterial({ envMap: uniforms.environmentMap.value }),
        outputColorSpace: THREE.LinearSRGBColorSpace,
      };
    default:
      throw new Error(
        `bench/baselines: unknown baseline '${id}' (known: ${Object.values(BASELINES)
          .flat()
          .map((b) => b.id)
          .join(', ')})`,
      );
  }
}
