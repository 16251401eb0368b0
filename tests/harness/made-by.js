// What renders this run: the session's engine and browser version (startLab's lab) and the
// WebGL renderer string (WEBGL_debug_renderer_info). A reference made by the same pair is
// compared exactly (SwiftShader renders the same bytes on every launch of one browser version);
// any other pair (a new Chromium, a GPU) is compared with the grading metric (expectMatchesReference).

/** { browser: 'chromium 156.0.…', renderer: 'ANGLE (… SwiftShader …)' } of `page`, a lab page. */
export async function madeBy(lab, page) {
  const renderer = await page.evaluate(() => {
    const gl = window.lab?.renderer?.getContext?.() ?? document.createElement('canvas').getContext('webgl2');
    if (!gl) return 'no WebGL';
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
  });
  return { browser: `${lab.engine} ${lab.version}`, renderer };
}
