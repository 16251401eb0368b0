// The dependency rules of the dependency-cruiser config, on a small tree of the repository's rooms: each
// import that points up is caught by the rule named for it, and the imports that point down pass.
// (`npm run lint`, which `npm test` runs first, applies the same rules to the repository.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { cruise } from 'dependency-cruiser';

const config = createRequire(import.meta.url)('../../.dependency-cruiser.cjs');

// [importer, what it imports, the rule that must catch it (null: allowed)]
const CASES = [
  ['js/viewer.js', '../course/grade/grade.js', 'shipped-tree-is-closed'],
  ['handin/app.js', '../infra/open-page.js', 'shipped-tree-is-closed'],
  ['js/viewer.js', '../handin/app.js', 'handin-is-the-students-page'],
  ['lesson/metric.js', '../js/viewer.js', 'lesson-core-is-pure'],
  ['lesson/capture.js', '../js/keys.js', 'lesson-core-is-pure'],
  ['js/keys.js', '../lesson/capture.js', null],
  ['research/bench/run.js', '../../handin/bundle.js', 'handin-is-the-students-page'],
  ['tests/unit/x.test.js', '../../handin/bundle.js', null],
  ['infra/browser.js', '../tools/ensure-chromium.js', 'infra-below-course'],
  ['course/grade/grade.js', '../../research/bench/run.js', 'course-below-research'],
  ['course/grade/grade.js', '../moodle/bulk.js', 'grader-knows-no-moodle'],
  ['research/bench/run.js', '../../tools/bench.js', 'research-below-tools'],
  ['tools/grade.js', '../tests/harness/compare.js', 'tools-below-tests'],
  ['course/grade/missing.js', './nowhere.js', 'not-to-unresolvable'],
  ['handin/app.js', '../lesson/pages.js', null],
  ['infra/open-page.js', '../lesson/capture.js', null],
  ['course/moodle/bulk.js', '../grade/grade.js', null],
  ['research/bench/run.js', '../../course/grade/grade.js', null],
  ['tools/grade.js', '../course/moodle/bulk.js', null],
  ['tests/unit/x.test.js', '../../tools/grade.js', null],
];

function tree(importer, target) {
  const root = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-rooms-'));
  const write = (file, text) => {
    fs.mkdirSync(path.dirname(path.join(root, file)), { recursive: true });
    fs.writeFileSync(path.join(root, file), text);
  };
  write(importer, `import '${target}';\n`);
  const resolved = path.posix.join(path.posix.dirname(importer), target);
  if (!resolved.includes('nowhere')) write(resolved, 'export const x = 1;\n');
  return root;
}

for (const [importer, target, rule] of CASES) {
  test(`${importer} importing ${target}: ${rule ?? 'allowed'}`, async () => {
    const root = tree(importer, target);
    try {
      const rooms = fs.readdirSync(root);
      const { output } = await cruise(rooms, {
        ruleSet: { forbidden: config.forbidden },
        ...config.options,
        validate: true,
        baseDir: root,
      });
      const names = output.summary.violations.map((v) => v.rule.name);
      assert.deepEqual(names, rule ? [rule] : []);
    } finally {
      fs.rmSync(root, { recursive: true, force: true });
    }
  });
}
