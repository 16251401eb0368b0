// The student's shaders on the page: their sources, compiling them into the lesson material,
// compile errors as data (lab.shaderErrors) and on screen at the HTML line, lint warnings, and
// replacing the sources (Reload shaders, or a tool giving another file's shaders).

import { captureShaderErrors, scriptTagLine } from './shader-errors.js';
import { lintShaders } from './shader-lint.js';
import { fetchShaderSources } from './shader-reload.js';

/**
 * ids: { vertex, fragment } script ids; sources: their text (js/shader-reload.js's readSources);
 * scene: js/scene.js's; viewer, messages, t as elsewhere; pageName: the file name without .html
 * (messages say which file to edit); reapply(keys): applies the keys of uniforms that new
 * sources declare for the first time (js/state.js's applyKeys, without drawing).
 */
export function createShaders({ ids, sources, scene, viewer, messages, t, pageName, reapply }) {
  const errors = []; // { stage, line (in the HTML file), message }: lab.shaderErrors
  const warnings = []; // lint warnings, as shown: lab.warnings
  const ownHtml = () =>
    fetch(location.href, { cache: 'no-store' })
      .then((r) => r.text())
      .catch(() => '');
  let html = ownHtml; // the HTML the sources came from, for their line numbers

  const capture = captureShaderErrors(viewer.renderer, {
    sources,
    ids,
    lineWord: t('line'),
    html: () => html(),
    report: (stage, text, entries = []) => {
      errors.push(...entries.map((e) => ({ stage, line: e.htmlLine, message: e.message })));
      messages.show(t('shaderError', { stage, file: `${pageName}.html` }), { kind: 'error', detail: text, group: 'shader' });
      scene.setFailed(true);
      viewer.requestRender();
    },
  });

  /** Gives the lesson material the current sources. */
  function compile() {
    scene.material.vertexShader = sources.vertex;
    scene.material.fragmentShader = sources.fragment;
    scene.material.needsUpdate = true;
  }

  /** Shows the lint warnings of the current sources, at their HTML lines, in a quieter style. */
  async function lint() {
    const text = await html();
    warnings.length = 0;
    for (const w of lintShaders(sources)) {
      const tagLine = scriptTagLine(text, ids[w.stage]);
      const shown = t(`warn_${w.code}`, { ...w, file: `${pageName}.html`, line: tagLine ? tagLine + w.line - 1 : w.line });
      warnings.push(shown);
      messages.show(shown, { kind: 'warning', group: 'shader' });
    }
  }

  /** Compiles and draws; settles once the frame is drawn and every error and warning is known. */
  async function settle() {
    await viewer.requestRender();
    await Promise.all([capture.settled(), lint()]);
    await viewer.requestRender();
  }

  /** Replaces the sources, recompiles, draws; resolves to whether they compiled. */
  async function replace(fresh, fromHtml = ownHtml) {
    messages.clear('shader');
    errors.length = 0;
    Object.assign(sources, fresh);
    html = fromHtml;
    // The set of uniforms follows the new text (a student who declares roughness gets it).
    const newKeys = scene.declare(sources);
    compile();
    scene.setFailed(false);
    if (newKeys.length > 0) await reapply(newKeys);
    await settle();
    return !scene.failed;
  }

  return {
    sources,
    errors,
    warnings,
    lint,
    settled: () => capture.settled(),
    /** Reload shaders: reads the page's file again; keeps everything else as it is. */
    async reload() {
      let fresh;
      try {
        fresh = await fetchShaderSources(location.href, ids);
      } catch (error) {
        messages.show(t('reloadFailed', { reason: error.message }), { kind: 'error' });
        return;
      }
      if (await replace(fresh)) messages.show(t('shadersReloaded'), { kind: 'notice', group: 'shader' });
    },
    /**
     * Another file's shaders (the grader, the hand-in page): `html`, the text of that file, gives
     * the line numbers of lab.shaderErrors and the warnings. Resolves to whether they compiled.
     */
    set({ vertex, fragment }, { html: text } = {}) {
      return replace({ vertex, fragment }, text === undefined ? ownHtml : () => Promise.resolve(text));
    },
  };
}
