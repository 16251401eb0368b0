// Meshes for the extreme sweeps, made from the bundled OBJ files: a mesh
// scaled to 1e-4 or 1e4 before the page fits it to the unit sphere (meshFromObj), and one whose
// texture coordinates all collapse to one point (every UV triangle degenerate: the tangent
// frames fall back, computeTangentFrames, and uv derivatives are 0). Written under tests/output/ (git
// ignores it) so the tests' static server, rooted at the repository, serves them.

import fs from 'node:fs';
import path from 'node:path';

/** OBJ text with every vertex position multiplied by `factor` (texture coordinates and normals kept). */
export function scaleObj(text, factor) {
  return text.replace(/^v[ \t]+(\S+)[ \t]+(\S+)[ \t]+(\S+)/gm, (_, x, y, z) => `v ${[x, y, z].map((c) => Number(c) * factor).join(' ')}`);
}

/** OBJ text with every texture coordinate replaced by (u, v): all UV triangles have zero area. */
export function collapseUvs(text, [u, v] = [0.5, 0.5]) {
  const out = text.replace(/^vt[ \t].*$/gm, `vt ${u} ${v}`);
  if (out === text) throw new Error('accuracy/fixtures: the mesh has no vt lines to collapse');
  return out;
}

// name -> [source mesh, transform]
export const FIXTURES = {
  'sphere-1e-4': ['sphere', (t) => scaleObj(t, 1e-4)],
  'teapot-1e4': ['teapot', (t) => scaleObj(t, 1e4)],
  'sphere-collapsed-uvs': ['sphere', (t) => collapseUvs(t)],
};

/**
 * Writes the fixtures to `dir` (inside `root`); returns name -> path relative to `root`, the form
 * the pages' `mesh` parameter takes.
 */
export function writeFixtures(root, dir = 'tests/output/accuracy/meshes') {
  fs.mkdirSync(path.join(root, dir), { recursive: true });
  const paths = {};
  for (const [name, [source, transform]] of Object.entries(FIXTURES)) {
    const text = fs.readFileSync(path.join(root, 'data/meshes', `${source}.obj`), 'utf8');
    const file = `${dir}/${name}.obj`;
    fs.writeFileSync(path.join(root, file), transform(text));
    paths[name] = file;
  }
  return paths;
}
