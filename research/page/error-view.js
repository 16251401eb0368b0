// "Error vs reference" (errorView=1; the bench README): instead of the picture, a heatmap of
// how far the current variant's bytes are from the lesson's per-fragment highp shading, computed
// on the GPU. Each frame draws the scene twice into 8-bit multisampled targets, once with the
// lesson's material (on the bundled sphere when the tessellation is a variant) and once as the
// page shows it, and a full-screen pass shows max over r, g, b of |a - b| in 8-bit steps (LSB)
// through a colour scale, with a legend. 8-bit targets on purpose: the error a student sees is
// the error in what reaches the screen, after the lesson's own rounding.

import * as THREE from 'three';

// A layer only the heatmap quad is on: while the view is on, the page's render of its scene
// sees just the quad, and the two passes (default layer) never see it.
const HEATMAP_LAYER = 31;
// Colour per error level, 1, 2, 4, ... >= 32 LSB, on a log scale (0 stays black): even 1 LSB,
// invisible in the picture itself, shows.
const LEVELS = [1, 2, 4, 8, 16, 32];
const COLORS = [
  [0.15, 0.15, 0.75],
  [0.0, 0.55, 1.0],
  [0.0, 0.8, 0.35],
  [1.0, 0.9, 0.0],
  [1.0, 0.45, 0.0],
  [1.0, 0.0, 0.35],
];

const glslColor = ([r, g, b]) => `vec3(${r.toFixed(3)}, ${g.toFixed(3)}, ${b.toFixed(3)})`;

const FRAGMENT = `uniform sampler2D reference;
uniform sampler2D variant;
vec3 heat(float lsb) {
  if (lsb < 0.5) return vec3(0.0);
  float t = clamp(log2(lsb), 0.0, ${(LEVELS.length - 1).toFixed(1)});
  ${COLORS.slice(0, -1)
    .map((c, i) => `if (t < ${(i + 1).toFixed(1)}) return mix(${glslColor(c)}, ${glslColor(COLORS[i + 1])}, t - ${i.toFixed(1)});`)
    .join('\n  ')}
  return ${glslColor(COLORS[COLORS.length - 1])};
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);  // the targets are the canvas's size: one texel per pixel
  vec3 d = abs(texelFetch(reference, p, 0).rgb - texelFetch(variant, p, 0).rgb) * 255.0;
  gl_FragColor = vec4(heat(floor(max(d.r, max(d.g, d.b)) + 0.5)), 1.0);
}`;

function createLegend(t) {
  const box = document.createElement('div');
  box.className = 'lab-error-legend';
  box.style.cssText =
    'position:fixed;right:8px;bottom:8px;padding:6px 10px;border-radius:4px;background:rgba(20,20,30,.85);' +
    'color:#eee;font-size:12px;z-index:6;max-width:320px';
  const swatch = (rgb, label) =>
    `<span style="display:inline-flex;align-items:center;gap:3px;margin-right:6px"><span style="width:12px;height:12px;` +
    `background:rgb(${rgb.map((c) => Math.round(255 * c)).join(',')});border:1px solid #888"></span>${label}</span>`;
  box.innerHTML = `<div style="margin-bottom:4px"></div>${swatch([0, 0, 0], '0')}${LEVELS.map((n, i) =>
    swatch(COLORS[i], i === LEVELS.length - 1 ? `≥${n}` : String(n)),
  ).join('')} LSB`;
  box.firstChild.textContent = t('errorViewLegend');
  box.hidden = true;
  document.body.appendChild(box);
  return box;
}

/**
 * page: { viewer, mesh, material = the lesson's, t } (the research plugin's);
 * referenceGeometry(): the geometry the reference pass uses. Returns draw(), to call before the
 * page's render each frame, and setEnabled(on).
 */
export function createErrorView(page, { referenceGeometry }) {
  const { viewer, mesh } = page;
  const { renderer, scene, camera } = viewer;
  const targets = [0, 1].map(() => new THREE.WebGLRenderTarget(1, 1, { samples: 4, type: THREE.UnsignedByteType }));
  const quad = new THREE.Mesh(
    new THREE.PlaneGeometry(2, 2),
    new THREE.ShaderMaterial({
      uniforms: { reference: { value: targets[0].texture }, variant: { value: targets[1].texture } },
      vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
      fragmentShader: FRAGMENT,
      depthTest: false,
      depthWrite: false,
    }),
  );
  quad.frustumCulled = false;
  quad.layers.set(HEATMAP_LAYER);
  // Back to the default layer once the heatmap is drawn, so any other render of the scene
  // between frames (a snapshot, lab.geometryPass) sees the scene, not the heatmap.
  quad.onAfterRender = () => camera.layers.set(0);
  scene.add(quad);
  const legend = createLegend(page.t);
  let enabled = false;
  const size = new THREE.Vector2();

  function renderInto(target, material, geometry) {
    const saved = { material: mesh.material, geometry: mesh.geometry };
    mesh.material = material;
    mesh.geometry = geometry;
    mesh.children.forEach((child) => {
      child.geometry = geometry;
    });
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    mesh.material = saved.material;
    mesh.geometry = saved.geometry;
    mesh.children.forEach((child) => {
      child.geometry = saved.geometry;
    });
  }

  function draw() {
    camera.layers.set(0);
    if (!enabled) return;
    renderer.getDrawingBufferSize(size);
    for (const target of targets) if (target.width !== size.x || target.height !== size.y) target.setSize(size.x, size.y);
    const saved = renderer.getRenderTarget();
    // The page's current material (a variant, or the lesson itself: then the heatmap is black).
    renderInto(targets[0], page.material, referenceGeometry());
    renderInto(targets[1], mesh.material, mesh.geometry);
    renderer.setRenderTarget(saved);
    camera.layers.set(HEATMAP_LAYER); // the page's render now draws only the heatmap
  }

  return {
    draw,
    setEnabled(on) {
      enabled = on;
      legend.hidden = !on;
      if (!on) camera.layers.set(0);
      viewer.requestRender();
    },
  };
}
