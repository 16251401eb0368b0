#!/usr/bin/env node
// npm run similarity -- HANDINS... [--against [LABEL=]DIR|ZIP]... [--out DIR]
// similarity.html again for a class already graded, without rendering: the class compared with
// itself and, with --against, with pages from elsewhere (similarityOnly). Grades,
// report.html and feedback are left as the grading wrote them.
// Exit codes: 0 written, 1 could not (the message says why), 2 bad arguments.
import path from 'node:path';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';
import { readOutside, parseAgainst } from '../course/similarity/outside-corpus.js';
import { outsideSummary } from '../course/similarity/outside-html.js';
import { similarityOnly } from '../course/similarity/rerun.js';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const USAGE = 'usage: npm run similarity -- HANDINS... [--against [LABEL=]DIR|ZIP]... [--out DIR]   (default DIR: grading)';
let args;
try {
  args = parseArgs({
    allowPositionals: true,
    options: {
      against: { type: 'string', multiple: true },
      out: { type: 'string', default: 'grading' },
      help: { type: 'boolean', short: 'h' },
    },
  });
} catch (err) {
  console.error(`similarity: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const { values: v, positionals } = args;
if (v.help || positionals.length === 0) {
  console.error(v.help ? USAGE : `similarity: give hand-in zips or folders\n${USAGE}`);
  process.exit(v.help ? 0 : 2);
}
try {
  const against = v.against ? await readOutside(v.against.map(parseAgainst)) : null;
  const result = await similarityOnly({ inputs: positionals, against, out: path.resolve(v.out), root: REPO_ROOT });
  console.log(`similarity: ${result.handins} hand-ins compared: ${result.file}`);
  if (result.outside) console.log(outsideSummary(result.outside));
  for (const note of result.notes) console.log(`note: ${note}`);
} catch (err) {
  console.error(err.message.startsWith('similarity') ? err.message : `similarity: ${err.message}`);
  process.exit(1);
}
