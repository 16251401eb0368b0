// Shader compile and link errors, reported at the line of the HTML file the student edits.
// three.js prepends its own prefix (precision, #defines, built-in declarations) to the page's
// GLSL, so the driver's line numbers are off by that prefix; we take it off and add the line
// where the script tag's text starts in the page.

const ERROR_LINE = /^(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/;

/** Splits a GLSL info log into { severity, line, message } entries (line in the full source). */
export function parseInfoLog(log) {
  const entries = [];
  for (const text of log.split('\n').map((t) => t.trim())) {
    const m = ERROR_LINE.exec(text);
    const last = entries.at(-1);
    // A message quoting a line break (ANGLE's for an #extension it refuses: "'\n' : ...") goes
    // on past the log's own line break: an open quote joins the next line to it.
    if (!m && last && (last.message.match(/'/g) ?? []).length % 2 === 1) last.message += `\\n${text}`;
    else if (m) entries.push({ severity: m[1].toLowerCase(), line: Number(m[2]), message: m[3] });
    else if (text) entries.push({ severity: 'error', line: null, message: text });
  }
  return entries;
}

/** 1-based line of the HTML file where the text of `<script id="ID">` begins. */
export function scriptTagLine(html, id) {
  const at = html.search(new RegExp(`<script[^>]*id=["']${id}["'][^>]*>`));
  if (at < 0) return null;
  const textStart = html.indexOf('>', at) + 1;
  return html.slice(0, textStart).split('\n').length;
}

/**
 * Maps the entries of one shader's log to the page: `prefixLines` is how many lines three.js
 * put before the student's text; `tagLine` the HTML line where that text starts (its first line
 * is the rest of the tag's own line).
 */
export function mapToPage(entries, { prefixLines, tagLine, studentSource }) {
  const lines = studentSource.split('\n');
  return entries.map((entry) => {
    if (entry.line === null) return { ...entry, htmlLine: null, quote: '' };
    const shaderLine = entry.line - prefixLines;
    const htmlLine = tagLine === null ? null : tagLine + shaderLine - 1;
    const quote = [-1, 0, 1]
      .map((d) => shaderLine + d)
      .filter((n) => n >= 1 && n <= lines.length)
      .map((n) => `${n === shaderLine ? '>' : ' '} ${tagLine === null ? n : tagLine + n - 1} | ${lines[n - 1]}`)
      .join('\n');
    return { ...entry, shaderLine, htmlLine, quote };
  });
}

/**
 * Installs renderer.debug.onShaderError. `sources` gives the student's text per stage,
 * `html()` a Promise of the page's own HTML text (for the tag lines); `report(kind, text, entries)`
 * receives one formatted report per failing stage ('vertex', 'fragment', or 'link' when both
 * compiled), and its entries (with `htmlLine`, null for a link error). `explain(stage, source,
 * entries)` gives, index for index, each entry's `hint` (or null) and its `hintText`, shown under it.
 */
export function captureShaderErrors(renderer, { sources, ids, html, report, lineWord = 'line', explain = () => [] }) {
  const pending = [];
  renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
    const stages = [
      ['vertex', vertexShader, sources.vertex, ids.vertex],
      ['fragment', fragmentShader, sources.fragment, ids.fragment],
    ];
    const failed = stages.filter(([, shader]) => !gl.getShaderParameter(shader, gl.COMPILE_STATUS));
    // Three's own console message has the full prefixed source; keep the gist in the console.
    console.error('three.js shader error', gl.getProgramInfoLog(program));
    if (failed.length === 0) {
      // Both stages compiled, so the program failed to link (a varying read in the fragment
      // shader that the vertex shader never declares, say): its log lines name no source line.
      const log = gl.getProgramInfoLog(program).trim();
      report(
        'link',
        log,
        parseInfoLog(log).map((e) => ({ ...e, line: null, htmlLine: null })),
      );
      return;
    }
    for (const [stage, shader, studentSource, id] of failed) {
      const full = gl.getShaderSource(shader);
      const prefixLines = full.split('\n').length - studentSource.split('\n').length;
      const entries = parseInfoLog(gl.getShaderInfoLog(shader) ?? '');
      const done = html().then((text) => {
        const mapped = mapToPage(entries, { prefixLines, tagLine: scriptTagLine(text, id), studentSource });
        const hints = explain(stage, studentSource, mapped);
        mapped.forEach((e, i) => Object.assign(e, { hint: hints[i]?.hint ?? null, hintText: hints[i]?.hintText ?? '' }));
        const shown = (e) => (e.htmlLine ? `${lineWord} ${e.htmlLine}: ${e.message}\n${e.quote}` : e.message);
        const body = mapped.map((e) => shown(e) + (e.hintText ? `\n→ ${e.hintText}` : '')).join('\n\n');
        report(stage, body, mapped);
      });
      pending.push(done);
    }
  };
  /** Settles once every error seen so far has been reported. */
  return { settled: () => Promise.all(pending) };
}
