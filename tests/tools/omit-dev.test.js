// What `npm run grade` needs at run time is in the package manifest's "dependencies": the repository's files
// (those git would commit: tracked or new, not ignored) copied to a folder of their own,
// `npm ci --omit=dev` there from npm's cache, and one hand-in graded on one small scene. The same
// grading checks that without Moodle input no module of course/moodle/ is loaded (the Moodle
// adapter sits at the grader's edge): a resolve hook (node:module register(), given to the CLI by
// NODE_OPTIONS=--import) writes down every module the CLI resolves.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { readKitPages } from '../../course/kit/pages.js';
import { readmeFor, zipFiles } from '../fixtures/handin-zips.js';
import { LESSONS } from '../../lesson/pages.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-omit-dev-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const repo = path.join(tmp, 'repo');
const SCENES = { size: '64x64', pages: { phong: [{ name: 'default', points: 1, params: { axes: '0' } }] } };
const HOOKS = `import fs from 'node:fs';
export async function resolve(specifier, context, next) {
  const resolved = await next(specifier, context);
  if (resolved.url.startsWith('file:')) fs.appendFileSync(process.env.RESOLVED_LOG, resolved.url + '\\n');
  return resolved;
}
`;

const run = (command, args, env = {}, cwd = repo) =>
  spawnSync(command, args, { cwd, encoding: 'utf8', timeout: 300_000, env: { ...process.env, ...env } });
// The modules one run of the CLI resolved, as paths inside the copy.
const resolvedBy = (log) =>
  fs
    .readFileSync(log, 'utf8')
    .trim()
    .split('\n')
    .map((url) => path.relative(repo, fileURLToPath(url)));

const runs = {};
before(() => {
  const listed = run('git', ['ls-files', '-z', '--cached', '--others', '--exclude-standard'], {}, ROOT);
  assert.equal(listed.status, 0, listed.stderr ?? listed.error);
  for (const file of listed.stdout.split('\0').filter(Boolean)) {
    const from = path.join(ROOT, file);
    if (!fs.statSync(from, { throwIfNoEntry: false })?.isFile()) continue; // deleted in the working tree
    fs.mkdirSync(path.dirname(path.join(repo, file)), { recursive: true });
    fs.copyFileSync(from, path.join(repo, file));
  }
  const flags = ['--omit=dev', '--no-audit', '--no-fund'];
  runs.install = run('npm', ['ci', ...flags, '--offline']);
  if (runs.install.status !== 0) runs.install = run('npm', ['ci', ...flags]);

  const handins = path.join(tmp, 'handins');
  fs.mkdirSync(handins);
  const { solution } = readKitPages(ROOT);
  fs.writeFileSync(
    path.join(handins, 'VID_practica03_Grupo01.zip'),
    zipFiles({ ...Object.fromEntries(LESSONS.map((p) => [p, solution[p]])), 'README.md': readmeFor(1) }),
  );
  fs.writeFileSync(path.join(tmp, 'scenes.json'), JSON.stringify(SCENES));
  fs.writeFileSync(path.join(tmp, 'hooks.mjs'), HOOKS);
  fs.writeFileSync(path.join(tmp, 'register.mjs'), "import { register } from 'node:module';\nregister('./hooks.mjs', import.meta.url);\n");
  fs.writeFileSync(path.join(tmp, 'worksheet.csv'), 'Name,Mark\nAna,7\n');
  const grade = (name, extra) => {
    const log = path.join(tmp, `${name}.modules`);
    fs.writeFileSync(log, '');
    const env = { NODE_OPTIONS: `--import=${pathToFileURL(path.join(tmp, 'register.mjs'))}`, RESOLVED_LOG: log };
    const out = path.join(tmp, name);
    runs[name] = {
      out,
      log,
      ...run('npm', ['run', 'grade', '--', handins, '--out', out, '--jobs', '1', '--scenes', path.join(tmp, 'scenes.json'), ...extra], env),
    };
  };
  if (runs.install.status !== 0) return;
  grade('plain', []);
  grade('moodle', ['--worksheet', path.join(tmp, 'worksheet.csv')]);
});

test('npm ci --omit=dev installs from the lock file', () => {
  assert.equal(runs.install.status, 0, runs.install.stderr);
  assert.ok(!fs.existsSync(path.join(repo, 'node_modules', 'pixelmatch')), 'a devDependency was installed');
});

test('npm run grade grades a hand-in with the run-time dependencies alone: exit 0, grades.csv', () => {
  const { status, stdout, stderr, out } = runs.plain;
  assert.equal(status, 0, `${stdout}\n${stderr}`);
  const [header, row, ...rest] = fs.readFileSync(path.join(out, 'grades.csv'), 'utf8').trim().split('\n');
  assert.equal(header, 'file,group,total,phong,envMapping,normalMapping,reason');
  assert.match(row, /VID_practica03_Grupo01\.zip,1,100,100,0,0,$/);
  assert.deepEqual(rest, []);
  for (const file of ['report.html', 'similarity.html']) assert.ok(fs.existsSync(path.join(out, file)), file);
  assert.deepEqual(fs.readdirSync(path.join(out, 'feedback')), ['VID_practica03_Grupo01.html']);
});

test('a grading without Moodle input loads no module of course/moodle/', () => {
  const modules = resolvedBy(runs.plain.log);
  assert.ok(modules.includes(path.join('course', 'grade', 'grade.js')), 'the hook saw the grader');
  assert.deepEqual(
    modules.filter((m) => m.startsWith(`course${path.sep}moodle${path.sep}`)),
    [],
  );
});

test("with --worksheet the CLI goes through the Moodle adapter, which refuses a worksheet not Moodle's", () => {
  const { status, stderr, out } = runs.moodle;
  assert.equal(status, 1, stderr);
  assert.match(stderr, /not a Moodle grading worksheet's in English or Spanish/);
  assert.ok(resolvedBy(runs.moodle.log).includes(path.join('course', 'moodle', 'roundtrip.js')));
  assert.ok(!fs.existsSync(path.join(out, 'grades.csv')), 'refused before any grading');
});
