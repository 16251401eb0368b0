// The GLSL ES 1.00 habits (HABIT_CASES) compiled in one engine's page, in
// each language: what the error panel (or, for a habit that compiles, the warnings) shows and
// what lab.shaderErrors carries. One page per language, every case through lab.setShaders.
import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { openPage } from '../../infra/open-page.js';
import { REPO_ROOT } from '../../infra/browser.js';
import { scriptTagLine } from '../../js/shader-errors.js';
import { hintText } from '../../js/glsl-habits.js';
import { LANGUAGES } from '../../js/i18n.js';
import { HABIT_CASES } from '../fixtures/glsl-habits.js';

const PAGE = 'simpleTexture.html';

/** Compiles every habit case on `lab`'s engine, in es and en, and asserts what the page says. */
export async function expectHabitHints(lab) {
  const html = fs.readFileSync(path.join(REPO_ROOT, PAGE), 'utf8');
  const tagLine = { vertex: scriptTagLine(html, 'vertexShader'), fragment: scriptTagLine(html, 'fragmentShader') };
  for (const lang of LANGUAGES) {
    const opened = await openPage(lab, PAGE, { lang, size: '64x64' });
    try {
      for (const { name, shaders, hint, compiles = false } of HABIT_CASES) {
        const got = await opened.page.evaluate(async (s) => {
          const compiled = await window.lab.setShaders(s);
          return {
            compiled,
            shaderErrors: window.lab.shaderErrors.map((e) => ({ ...e })),
            panel: [...document.querySelectorAll('.lab-messages .lab-error, .lab-messages .lab-warning')]
              .map((e) => e.textContent)
              .join('\n'),
            warnings: [...window.lab.warnings],
          };
        }, shaders);
        const text = hintText(hint, lang, hint.stage);
        const where = `${lab.engine} ${lang} ${name}`;
        assert.equal(got.compiled, compiles, `${where}: compiled`);
        assert.ok(got.panel.includes(text), `${where}: the panel does not say\n${text}\nit shows:\n${got.panel}`);
        if (compiles) {
          assert.equal(got.warnings.filter((w) => w.includes(text)).length, 1, `${where}: warnings ${got.warnings}`);
          continue;
        }
        const hinted = got.shaderErrors.filter((e) => e.hint);
        assert.deepEqual(
          hinted.map(({ stage, line, hint: h }) => ({ stage, line, ...h })),
          [{ stage: hint.stage, line: tagLine[hint.stage] + hint.line - 1, id: hint.id, name: hint.name, use: hint.use ?? '' }],
          `${where}: ${JSON.stringify(got.shaderErrors)}`,
        );
        // Said under the error, not again as a warning.
        assert.ok(!got.warnings.some((w) => w.includes(text)), `${where}: also a warning`);
      }
    } finally {
      await opened.close();
    }
  }
}
