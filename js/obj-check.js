// Fast validation of Wavefront OBJ text before it reaches three's OBJLoader.
//
// Why: three's OBJLoader (examples/jsm/loaders, r187) never
// complains. It reads coordinates with parseFloat, so a bad number becomes NaN.
// It turns face indices into array offsets without a range check, so an index
// that is out of range reads `undefined` and puts NaN into the positions. It
// decides per triangle from the FIRST corner whether vt/vn indices exist, so a
// face like `f 1/1 2 3/3` ends up with NaN texture coordinates. It counts
// negative (relative) indices against the vertices read SO FAR. This scan
// follows the same rules and reports the first problem with its line number.
//
// OBJ reference: Paul Bourke, "Object Files (.obj)",
// http://paulbourke.net/dataformats/obj/

// A full-string decimal number: what parseFloat would read completely.
// Rejects "nan", "inf", "0x10" and "1.5abc", which parseFloat reads as
// NaN or silently cuts short.
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
const INTEGER = /^[+-]?\d+$/;
const WHITESPACE = /\s+/;

// How many numbers OBJLoader reads from each statement (extra ones, such as
// the w of `v x y z w` or vertex colours, are allowed if they are numbers).
const ARITY = {
  v: [3, 'x y z'],
  vt: [2, 'u v'],
  vn: [3, 'x y z'],
};

const KINDS = [
  { count: 'vertices', what: 'vertex' },
  { count: 'texcoords', what: 'texture coordinate' },
  { count: 'normals', what: 'normal' },
];

/**
 * Validates OBJ text. Throws an Error naming the line and the problem,
 * e.g. `OBJ: line 12: face refers to vertex 40 of 36`.
 *
 * @param {string} text - the contents of an .obj file
 * @returns {{vertices: number, texcoords: number, normals: number,
 *   faces: number, triangles: number, hasUVs: boolean, hasNormals: boolean}}
 *   counts; `hasUVs` / `hasNormals` are true only when EVERY face corner has
 *   a vt / vn index (OBJLoader fills gaps with (0,0) UVs and flat normals).
 */
export function checkObj(text) {
  if (typeof text !== 'string') {
    throw new TypeError(`OBJ: expected the file's text as a string, got ${typeof text}`);
  }

  const counts = { vertices: 0, texcoords: 0, normals: 0 };
  let faces = 0,
    triangles = 0,
    corners = 0,
    cornersWithUV = 0,
    cornersWithNormal = 0;

  // OBJLoader first turns \r\n into \n; do the same so that a continuation
  // backslash before \r\n is seen.
  const lines = (text.includes('\r\n') ? text.replace(/\r\n/g, '\n') : text).split('\n');

  for (let i = 0; i < lines.length; i++) {
    const lineNumber = i + 1;
    let line = lines[i];

    // A trailing backslash continues the statement on the next line
    // (OBJLoader joins these before splitting, so must we).
    while (line.endsWith('\\') && i + 1 < lines.length) line = line.slice(0, -1) + lines[++i];

    line = line.trim();
    if (line === '' || line[0] === '#' || line === '\0') continue;

    const tokens = line.split(WHITESPACE);
    const keyword = tokens[0];
    const where = `OBJ: line ${lineNumber}:`;

    if (Object.hasOwn(ARITY, keyword)) {
      // not `in`: 'constructor' is in every object
      const [needed, names] = ARITY[keyword];
      const values = tokens.slice(1);
      if (values.length < needed || !values.every((value) => NUMBER.test(value))) {
        throw new Error(`${where} ${keyword} needs ${needed} numbers (${names}), got "${line}"`);
      }

      counts[keyword === 'v' ? 'vertices' : keyword === 'vt' ? 'texcoords' : 'normals']++;
    } else if (keyword === 'f') {
      const cornerTokens = tokens.slice(1);
      if (cornerTokens.length < 3) {
        throw new Error(`${where} face has ${cornerTokens.length} vertices, needs at least 3`);
      }

      let layout = null;
      for (const corner of cornerTokens) {
        const cornerLayout = checkCorner(corner, counts, where);
        if (layout === null) layout = cornerLayout;
        else if (cornerLayout !== layout) {
          throw new Error(
            `${where} face mixes corner forms ("${cornerTokens[0]}" and "${corner}"); every corner needs the same v, v/vt, v//vn or v/vt/vn form`,
          );
        }
      }

      faces++;
      triangles += cornerTokens.length - 2;
      corners += cornerTokens.length;
      if (layout & 1) cornersWithUV += cornerTokens.length;
      if (layout & 2) cornersWithNormal += cornerTokens.length;
    } else if (keyword[0] === 'f') {
      // OBJLoader looks only at the first character, so "fo 1 2 3"
      // would be read as a face.
      throw new Error(`${where} unknown statement "${keyword}" (did you mean "f"?)`);
    }

    // Everything else (o, g, s, usemtl, mtllib, l, p, vp, ...) is not
    // checked here: it does not feed the triangle mesh.
  }

  if (faces === 0) throw new Error('OBJ: no faces found — is this an OBJ file?');

  return {
    vertices: counts.vertices,
    texcoords: counts.texcoords,
    normals: counts.normals,
    faces,
    triangles,
    hasUVs: cornersWithUV === corners,
    hasNormals: cornersWithNormal === corners,
  };
}

// Checks one face corner ("7", "7/3", "7//2", "7/3/2") against the elements
// declared so far. Returns its layout as bits: 1 = has vt, 2 = has vn.
function checkCorner(corner, counts, where) {
  const parts = corner.split('/');
  let layout = 0;
  for (let k = 0; k < parts.length; k++) {
    const part = parts[k];
    if (part === '' && k > 0) continue; // "7//2", "7/"
    if (parts.length > 3 || !INTEGER.test(part)) {
      throw new Error(`${where} face corner "${corner}" is not of the form v, v/vt, v//vn or v/vt/vn (whole numbers)`);
    }

    layout |= k;
    const { count, what } = KINDS[k];
    const available = counts[count];
    const index = parseInt(part, 10);

    // Negative indices count back from the last element read so far:
    // -1 is the most recent one (same rule as OBJLoader.parseVertexIndex).
    const resolved = index >= 0 ? index : available + index + 1;
    if (index === 0) {
      throw new Error(`${where} face refers to ${what} 0 of ${available} (OBJ indices start at 1)`);
    }

    if (resolved < 1 || resolved > available) {
      throw new Error(`${where} face refers to ${what} ${index} of ${available}`);
    }
  }

  return layout;
}
