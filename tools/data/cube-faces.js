// Which world direction each texel of a three.js cube-map face shows.
//
// 1. OpenGL picks a face by the major axis of the lookup vector r and reads
//    the face at (s, t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2) with this table
//    (OpenGL ES 3.0 spec, table 3.21 "Selection of cube map images"):
//        face  ma   sc   tc            face  ma   sc   tc
//        +x    rx  -rz  -ry            -x    rx  +rz  -ry
//        +y    ry  +rx  +rz            -y    ry  +rx  -rz
//        +z    rz  +rx  -ry            -z    rz  -rx  -ry
//    three.js uploads CubeTexture images with flipY = false, so image row 0
//    is t = 0 and column 0 is s = 0.
// 2. three.js looks a CubeTexture up with x negated: WebGLBackground.js and
//    WebGLMaterials.js premultiply backgroundRotation / envMapRotation by
//    diag(-1, 1, 1) when the cube texture is not a render target (the old
//    `flipEnvMap = -1`), and the backgroundCube shader samples
//    textureCube(envMap, backgroundRotation * vWorldDirection). So r is the
//    world direction d with x negated, r = (-dx, dy, dz).
// Inverting both steps: texel (s, t) of a face shows world direction
// d = (-rx, ry, rz) with r rebuilt from the table (|ma| = 1).

/** Face order expected by CubeTextureLoader.load([...]). */
export const FACES = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'];

/**
 * World direction (not normalised) shown by a face at texture coordinates
 * s, t in [0, 1], with s growing to the right and t growing down the image.
 */
export function faceDirection(face, s, t) {
  const sc = 2 * s - 1;
  const tc = 2 * t - 1;
  let r;
  switch (face) {
    case 'posx': r = [1, -tc, -sc]; break;
    case 'negx': r = [-1, -tc, sc]; break;
    case 'posy': r = [sc, 1, tc]; break;
    case 'negy': r = [sc, -1, -tc]; break;
    case 'posz': r = [sc, -tc, 1]; break;
    case 'negz': r = [-sc, -tc, -1]; break;
    default: throw new Error(`unknown cube face ${face}`);
  }
  return [-r[0], r[1], r[2]];
}

/**
 * three.js's equirectUv() (ShaderChunk's common chunk) for a unit direction:
 * u = atan(z, x) / 2pi + 0.5, v = asin(y) / pi + 0.5, with v = 1 at the top
 * of the panorama image (textures are uploaded with flipY = true).
 */
export function equirectUv([x, y, z]) {
  const u = Math.atan2(z, x) / (2 * Math.PI) + 0.5;
  const v = Math.asin(Math.max(-1, Math.min(1, y))) / Math.PI + 0.5;
  return [u, v];
}
