// Is a mesh closed (watertight)? Then, seen from outside its bounding sphere, none of its back
// faces can show, and the lesson material's flat back-face pass can be skipped, a saving the
// bench measures (its proposal C).
//
// Vertices are welded by position first: seams duplicate vertices for their UVs or normals,
// and an edge along a seam is still shared by two triangles of the surface.

/**
 * True when the (position-welded) triangle mesh is closed and consistently oriented outward:
 * every directed edge a→b is matched by exactly one b→a, and the enclosed signed volume is
 * positive. An inside-out mesh therefore keeps its back-face pass, which exists to show it.
 */
export function isClosed(geometry) {
  const position = geometry.attributes.position;
  if (!position || !geometry.index) return false;
  const weld = new Map();
  const id = new Int32Array(position.count);
  for (let i = 0; i < position.count; i++) {
    // 1e-6 of the unit bounding sphere: coincident in any mesh the loader fits.
    const key = `${Math.round(position.getX(i) * 1e6)},${Math.round(position.getY(i) * 1e6)},${Math.round(position.getZ(i) * 1e6)}`;
    if (!weld.has(key)) weld.set(key, weld.size);
    id[i] = weld.get(key);
  }
  const directed = new Map(); // a * 2^32 + b → how many triangles have the edge a→b
  const index = geometry.index.array;
  let volume = 0; // six times the signed volume (divergence theorem over the triangles)
  for (let t = 0; t < index.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = id[index[t + k]];
      const b = id[index[t + ((k + 1) % 3)]];
      if (a === b) continue; // a collapsed edge (a pole's degenerate triangle) bounds nothing
      const key = a * 4294967296 + b;
      directed.set(key, (directed.get(key) ?? 0) + 1);
    }
    const [i, j, k] = [index[t], index[t + 1], index[t + 2]];
    const [ax, ay, az] = [position.getX(i), position.getY(i), position.getZ(i)];
    const [bx, by, bz] = [position.getX(j), position.getY(j), position.getZ(j)];
    const [cx, cy, cz] = [position.getX(k), position.getY(k), position.getZ(k)];
    volume += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  for (const [key, count] of directed) {
    const a = Math.floor(key / 4294967296);
    const b = key % 4294967296;
    if (count !== 1 || directed.get(b * 4294967296 + a) !== 1) return false;
  }
  return directed.size > 0 && volume > 0;
}
