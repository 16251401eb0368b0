// The student's shaders on the page: their sources, compiling them into the lesson material,
// compile errors as data (lab.shaderErrors) and on screen at the HTML line, lint warnings, and
// replacing the sources (Reload shaders, or a tool giving another file's shaders).

import { captureShaderErrors, scriptTagLine } from './shader-errors.js';
import { lintShaders, givenNames } from './shader-lint.js';
import { explainErrors, findHabits, hintText } from './glsl-habits.js';
import { fetchShaderSources } from './shader-reload.js';

/**
 * ids: { vertex, fragment } script ids; sources: their text (readSources);
 * scene: createLessonScene's; viewer, messages, t as elsewhere; pageName: the file name without .html
 * (messages say which file to edit); reapply(keys): applies the keys of uniforms that new
 * sources declare for the first time (the state control's applyKeys, without drawing).
 */
export function createShaders({ ids, sources, scene, viewer, messages, t, pageName, reapply, lang = 'en' }) {
  const errors = []; // { stage, line (in the HTML file), message }: lab.shaderErrors
  const warnings = []; // lint warnings, as shown: lab.warnings
  const habitWarnings = []; // { stage, id, name, text, item }: the habits warned of, until an error explains one
  const ownHtml = () =>
    fetch(location.href, { cache: 'no-store' })
      .then((r) => r.text())
      .catch(() => '');
  let html = ownHtml; // the HTML the sources came from, for their line numbers
  const tagLines = { vertex: null, fragment: null }; // where each tag's text starts in it, once read

  const capture = captureShaderErrors(viewer.renderer, {
    sources,
    ids,
    lineWord: t('line'),
    html: () => html(),
    // A GLSL ES 1.00 habit behind an error: said under it, and kept as data for the grader.
    explain: (stage, source, entries) =>
      explainErrors(entries, source, stage).map((hint) => ({ hint, hintText: hintText(hint, lang, stage) })),
    report: (stage, text, entries = []) => {
      errors.push(...entries.map((e) => ({ stage, line: e.htmlLine, message: e.message, hint: e.hint ?? null })));
      // A habit warned of before the compile (the page's first lint) is said under its error now.
      for (const w of [...habitWarnings]) {
        if (w.stage !== stage || !entries.some((e) => e.hint?.id === w.id && e.hint.name === w.name)) continue;
        habitWarnings.splice(habitWarnings.indexOf(w), 1);
        if (warnings.includes(w.text)) warnings.splice(warnings.indexOf(w.text), 1);
        messages.remove(w.item);
      }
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

  // Where each tag's text starts in the HTML the sources came from (pageLine's lines); that text.
  async function readTagLines() {
    const text = await html();
    for (const stage of ['vertex', 'fragment']) tagLines[stage] = scriptTagLine(text, ids[stage]);
    return text;
  }

  /**
   * Shows the lint warnings of the current sources, at their HTML lines, in a quieter style:
   * what the compiler does not say, and the GLSL ES 1.00 habits no compile error explains
   * already (a lowered precision compiles; a habit the compiler refuses is said under its error).
   * Names the page's tag gives (`data-given`: what the kit declares) are not the student's to use yet.
   */
  async function lint() {
    const text = await readTagLines();
    await capture.settled(); // the errors known so far; one reported later takes its habit's warning away
    warnings.length = 0;
    const lineOf = (stage, line) => {
      const tagLine = scriptTagLine(text, ids[stage]);
      return tagLine ? tagLine + line - 1 : line;
    };
    const file = `${pageName}.html`;
    const show = (shown) => {
      warnings.push(shown);
      return messages.show(shown, { kind: 'warning', group: 'shader' });
    };
    for (const w of lintShaders(sources, { given: givenNames(text, ids) }))
      show(t(`warn_${w.code}`, { ...w, file, line: lineOf(w.stage, w.line) }));
    habitWarnings.length = 0;
    for (const stage of ['vertex', 'fragment']) {
      for (const habit of findHabits(sources[stage], stage)) {
        const explained = errors.some((e) => e.stage === stage && e.hint?.id === habit.id && e.hint.name === habit.name);
        if (explained) continue;
        const shown = t('warn_habit', { file, line: lineOf(stage, habit.line), hint: hintText(habit, lang, stage) });
        habitWarnings.push({ stage, id: habit.id, name: habit.name, text: shown, item: show(shown) });
      }
    }
  }

  /**
   * Compiles (three.js compiles a program on the frame that first draws it) and draws again once
   * every error and warning is known, for the page as shown. `draw: false` leaves out that second
   * frame, and `lint: false` the warnings: a tool that draws a snapshot next and reads no
   * warnings (the grader's drawings of known mistakes) pays for neither.
   */
  async function settle({ draw = true, lint: warn = true } = {}) {
    await viewer.requestRender();
    if (!warn) warnings.length = habitWarnings.length = 0;
    await Promise.all([capture.settled(), warn ? lint() : readTagLines()]);
    if (draw) await viewer.requestRender();
  }

  /** Replaces the sources, recompiles, draws (settle's options); resolves to whether they compiled. */
  async function replace(fresh, fromHtml = ownHtml, options = {}) {
    messages.clear('shader');
    errors.length = 0;
    Object.assign(sources, fresh);
    html = fromHtml;
    // The set of uniforms follows the new text (a student who declares roughness gets it).
    const newKeys = scene.declare(sources);
    compile();
    scene.setFailed(false);
    if (newKeys.length > 0) await reapply(newKeys);
    await settle(options);
    return !scene.failed;
  }

  return {
    sources,
    errors,
    warnings,
    lint,
    /** A line of one stage's text as the HTML file numbers it (as errors and warnings are). */
    pageLine: (stage, line) => (tagLines[stage] ? tagLines[stage] + line - 1 : line),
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
     * the line numbers of lab.shaderErrors and the warnings; `draw` and `lint` as settle's.
     * Resolves to whether they compiled.
     */
    set({ vertex, fragment }, { html: text, draw, lint: warn } = {}) {
      return replace({ vertex, fragment }, text === undefined ? ownHtml : () => Promise.resolve(text), { draw, lint: warn });
    },
  };
}
