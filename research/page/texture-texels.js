// The textures of a lesson page as the GPU holds them, read back for the float64 reference
// renderer in Node: JPEG decoders differ, so the reference samples the browser's own decode of
// the page's images, and its own mip levels are checked against the GPU's. Loaded on demand by
// the accuracy tools, never by the lessons themselves.

import { toBase64 } from './base64.js';

/**
 * Level 0 of a texture uniform exactly as the GPU holds it (RGBA8, read back through a
 * framebuffer): the decoded bytes of the page's image file. JPEG decoders differ by a few
 * levels (the standard fixes the IDCT only to a tolerance and leaves chroma upsampling open),
 * so the reference reads the browser's decode instead of guessing it. Rows in file order, top
 * first: undone three's flipY for 2D textures (cube faces are uploaded unflipped).
 * `level` > 0 reads a mip level instead (the reference builds its own; tests compare them).
 * @returns {{width: number, height: number, data: string} | {faces: object[]}} base64 RGBA bytes
 */
export function textureTexels(lab, uniform, { level = 0 } = {}) {
  const { renderer, uniforms } = lab;
  const texture = uniforms[uniform]?.value;
  if (!texture) throw new Error(`texture-texels: the page has no texture in uniform '${uniform}'`);
  const gl = renderer.getContext();
  const handle = renderer.properties.get(texture).__webglTexture;
  if (!handle) throw new Error(`texture-texels: '${uniform}' is not on the GPU yet (draw a frame first)`);
  const { state } = renderer;
  const saved = renderer.getRenderTarget();
  const framebuffer = gl.createFramebuffer();
  const levelSize = (n) => Math.max(1, n >> level);
  const read = (target, width, height, flip) => {
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, target, handle, level);
    const raw = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    const rows = flip ? new Uint8Array(raw.length) : raw;
    if (flip)
      for (let y = 0; y < height; y++) rows.set(raw.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
    return { width, height, data: toBase64(rows) };
  };
  try {
    // Through three's state cache, so its idea of the bound framebuffer stays true.
    state.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    if (texture.isCubeTexture) {
      return {
        faces: texture.image.map((image, i) =>
          read(gl.TEXTURE_CUBE_MAP_POSITIVE_X + i, levelSize(image.width), levelSize(image.height), false),
        ),
      };
    }
    const { width, height } = texture.image;
    return read(gl.TEXTURE_2D, levelSize(width), levelSize(height), texture.flipY);
  } finally {
    state.bindFramebuffer(gl.FRAMEBUFFER, null);
    renderer.setRenderTarget(saved);
    gl.deleteFramebuffer(framebuffer);
  }
}
