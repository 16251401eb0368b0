// The accuracy table printed by `npm run accuracy`: one line per page and scene.
//
// Columns: "shader" is the page's float colour target rounded to bytes against the float64
// reference (the accuracy that the goals are about); "canvas" is the 8-bit antialiased canvas
// against the same reference; "msaa" the canvas against the float target (no reference
// involved: what multisampling at triangle edges adds); "minified" the share of compared pixels
// whose largest 2D texture is minified (lambda > 0; '-' without one). For envMapping a second
// table compares the page with three's own envMap material (renderThreeMirror).

const pct = (x) => (x === null || x === undefined ? '-' : `${(100 * x).toFixed(2)}%`);
const lsb = (s) => [String(s.maxLsb), s.meanLsb.toFixed(4), pct(s.overOneShare)];

function table(header, lines) {
  const widths = header.map((h, i) => Math.max(h.length, ...lines.map((l) => l[i].length)));
  const fmt = (cells) => cells.map((c, i) => (i < 2 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
  return [fmt(header), widths.map((w) => '-'.repeat(w)).join('  '), ...lines.map(fmt)].join('\n');
}

/** The rows of runAccuracy as text tables. */
export function formatReport(rows) {
  const main = table(
    ['page', 'scene', 'pixels', 'shader max', 'mean', '>1 LSB', 'canvas max', 'mean', '>1 LSB', 'msaa max', 'minified'],
    rows.map((r) => [r.page, r.scene, String(r.shader.pixels), ...lsb(r.shader), ...lsb(r.canvas), String(r.msaa.maxLsb), pct(r.minified)]),
  );
  const mirrors = rows.filter((r) => r.three);
  if (!mirrors.length) return main;
  const three = table(
    ['page', 'scene', 'canvas vs three max', 'mean', '>1 LSB', 'float vs three max', 'mean', 'reference vs three max', 'mean'],
    mirrors.map((r) => [
      r.page,
      r.scene,
      ...lsb(r.three.canvas),
      String(r.three.shader.maxLsb),
      r.three.shader.meanLsb.toFixed(4),
      String(r.three.reference.maxLsb),
      r.three.reference.meanLsb.toFixed(4),
    ]),
  );
  return `${main}\n\nenvMapping against three.js's MeshPhongMaterial envMap (same page, same cube map):\n${three}`;
}
