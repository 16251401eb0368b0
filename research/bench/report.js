// The bench's results as markdown (this folder's RESULTS, also spliced into its README)
// and as the table printed by `npm run bench`. One table per lesson page, one row per variant.

const fixed = (x, digits = 1) => (Number.isFinite(x) ? x.toFixed(digits) : '–');
const cell = (e) => (e ? `${e.max} / ${fixed(e.mean, 3)}` : '–');
const geometry = (g) => (g ? `${g.radial.toExponential(1)} (${fixed(g.pixels, 2)} px)` : '');

const GOAL = 0.6;

/** Markdown for the whole run. */
export function markdown(results) {
  const { meta, pages, loads, objCheck, engineFrames } = results;
  const out = [];
  out.push(`Measured ${meta.date} on ${meta.cpus} CPUs (load average ${meta.loadBefore.map((x) => x.toFixed(1)).join(' ')} at the start,`);
  out.push(
    `${meta.loadAfter.map((x) => x.toFixed(1)).join(' ')} at the end), ${meta.browser}, SwiftShader, ${meta.frames} frames per row and size`,
  );
  out.push('(median; rows alternate frame by frame in one page; each frame is `renderer.render` + a 1-pixel `gl.readPixels`).');
  out.push("**× base**: median over rounds of the row's frame time over the first baseline's in the same round. Baseline");
  out.push("rows draw three.js's material alone (FrontSide, nothing else), as a three.js app would; the lesson rows are the page");
  out.push('as it is, with or without its flat back-face pass as the page decides (js/material.js; said under each table).');
  out.push('');
  out.push('Error columns, at 1024², as max / mean of |Δ| in 8-bit steps (LSB) per channel, over the pixels whose 3×3');
  out.push("neighbourhood the lesson's mesh covers (silhouettes excluded: multisampling blends them):");
  out.push("- **vs lesson**: against the lesson's own 8-bit output (per fragment, highp, exact sRGB) drawn in the same page;");
  out.push("- **vs float64**: against the float64 per-pixel reference of the lesson's equation (research/reference/page-reference.js,");
  out.push("  via research/accuracy/measure.js) on the page's geometry pass. On the textured pages its mipmap model differs from");
  out.push("  the GPU's where the texture is minified, so the lesson row itself is not 0 there; compare rows with it;");
  out.push('- **vs analytic sphere** (phong): against the unit sphere ray-traced in float64 (research/bench/analytic-sphere.js),');
  out.push('  so the tessellation shows; **geometry**: deepest point of the mesh inside the unit sphere, and the');
  out.push("  silhouette's inward shift at 1024².");
  out.push('');
  out.push('`mediump` rows are EMULATED fp16 (research/page/fp16-emulation.js: every intermediate rounded through');
  out.push('packHalf2x16/unpackHalf2x16); SwiftShader computes mediump in fp32, so their frame time measures the emulation');
  out.push('and says nothing about fp16 speed. Probe rows remove one piece of the lesson to price it (they change the');
  out.push('picture); floor rows show what a frame costs before shading; proposal rows keep the formula and the values.');
  for (const page of pages) {
    out.push('');
    out.push(`### ${page.lesson}`);
    out.push('');
    const analytic = page.rows.some((r) => r.error?.vsAnalytic);
    const head = ['row', '512² ms', '× base', '1024² ms', '× base', 'vs lesson', 'vs float64'];
    if (analytic) head.push('vs analytic sphere', 'geometry');
    out.push(`| ${head.join(' | ')} |`);
    out.push(`|${head.map((h, i) => (i === 0 ? '---' : '---:')).join('|')}|`);
    for (const r of page.rows) {
      if (r.failed) {
        out.push(`| ${r.label} | failed: ${r.failed} |`);
        continue;
      }
      const cells = [
        r.label,
        fixed(r.ms[512]),
        fixed(r.ratio[512], 2),
        fixed(r.ms[1024]),
        fixed(r.ratio[1024], 2),
        cell(r.error?.vsLesson),
        cell(r.error?.vsFloat64),
      ];
      if (analytic) cells.push(cell(r.error?.vsAnalytic), geometry(r.geometry));
      out.push(`| ${cells.join(' | ')} |`);
    }
    const lesson = page.rows.find((r) => r.id === 'lesson');
    const verdict = lesson?.ratio?.[1024] <= GOAL ? 'met' : 'not met';
    out.push('');
    out.push(`Goal (lesson ≤ ${GOAL}× ${page.baseline} at 1024²): ${fixed(lesson?.ratio?.[1024], 2)}× — ${verdict}.`);
    if (page.pageBackFaces !== null && page.pageBackFaces !== undefined) {
      out.push(`The page ${page.pageBackFaces ? 'draws' : 'skips'} its back-face pass in this view; rows not saying otherwise follow it.`);
    }
    if (page.referenceNote) out.push(`Float64 reference: ${page.referenceNote}`);
  }
  if (loads?.length) {
    out.push('');
    out.push('### Page load');
    out.push('');
    out.push('| page | load → lab.ready, ms (median of 5) | min – max | frames drawn in 2 s idle after ready (max of 5) |');
    out.push('|---|---:|---:|---:|');
    for (const l of loads) out.push(`| ${l.page} | ${fixed(l.median, 0)} | ${fixed(l.min, 0)} – ${fixed(l.max, 0)} | ${l.idleFrames} |`);
  }
  if (objCheck) {
    out.push('');
    out.push('### OBJ check');
    out.push('');
    out.push('| faces | checkObj, ms (best of 3) | OBJLoader.parse, ms (best of 3) | checkObj / parse |');
    out.push('|---:|---:|---:|---:|');
    out.push(`| ${objCheck.faces} | ${fixed(objCheck.checkMs, 0)} | ${fixed(objCheck.parseMs, 0)} | ${fixed(objCheck.ratio, 2)}× |`);
  }
  if (engineFrames) {
    const names = Object.keys(engineFrames.versions);
    out.push('');
    out.push('### Frame time by engine');
    out.push('');
    out.push(`Default scene at ${engineFrames.size}, median of ${engineFrames.frames} frames in one page, ms.`);
    out.push('');
    out.push(`| page | ${names.map((n) => `${n} ${engineFrames.versions[n]}`).join(' | ')} |`);
    out.push(`|---|${names.map(() => '---:').join('|')}|`);
    for (const r of engineFrames.rows) out.push(`| ${r.page} | ${names.map((n) => fixed(r.ms[n], 1)).join(' | ')} |`);
  }
  return `${out.join('\n')}\n`;
}

const BEGIN = '<!-- bench results: begin (written by npm run bench) -->';
const END = '<!-- bench results: end -->';

/**
 * `doc` with the text between its results markers replaced by `text`, so what people wrote around
 * the bench's tables (the README's prose, RESULTS' other sections) stays; a new document (`doc`
 * null) is the marked results alone.
 */
export function spliceResults(doc, text) {
  if (doc === null) return `${BEGIN}\n${text}${END}\n`;
  const a = doc.indexOf(BEGIN);
  const b = doc.indexOf(END);
  if (a < 0 || b < a)
    throw new Error(`bench/report: the document has no '${BEGIN}' … '${END}' section; add the two markers where the results go`);
  return `${doc.slice(0, a + BEGIN.length)}\n${text}${doc.slice(b)}`;
}
