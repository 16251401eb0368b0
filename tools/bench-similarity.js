#!/usr/bin/env node
// npm run bench:similarity [-- --handins N] [--outside M]: the similarity step of a grading on a
// generated class of N hand-ins against M generated pages from elsewhere, timed part by part
// (benchSimilarity); prints a table, the machine's cores and load.
// Exit codes: 0 measured, 1 the step failed, 2 bad arguments.
import os from 'node:os';
import { parseArgs } from 'node:util';
import { benchSimilarity, similarityTable } from '../research/bench/similarity.js';

const USAGE = 'usage: npm run bench:similarity -- [--handins N (default 300)] [--outside M (default 3000)]';
let values;
try {
  ({ values } = parseArgs({
    options: {
      handins: { type: 'string', default: '300' },
      outside: { type: 'string', default: '3000' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`bench-similarity: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const [handins, outsidePages] = [Number(values.handins), Number(values.outside)];
if (values.help || !(Number.isInteger(handins) && handins >= 2) || !(Number.isInteger(outsidePages) && outsidePages >= 1)) {
  console.error(values.help ? USAGE : `bench-similarity: --handins >= 2 and --outside >= 1, whole numbers\n${USAGE}`);
  process.exit(values.help ? 0 : 2);
}
try {
  const r = await benchSimilarity({ handins, outsidePages });
  console.log(similarityTable(r.rows));
  console.log(
    `\n${handins} hand-ins against ${r.pages} outside pages: ${r.scored} page pairs scored statement by statement; ${r.matches} matches listed, ` +
      `${r.handinsMatched} hand-ins with one (${r.copies} generated as copies). ${os.availableParallelism()} cores, load ${os
        .loadavg()
        .map((l) => l.toFixed(1))
        .join(' ')}.`,
  );
} catch (err) {
  console.error(`bench-similarity: ${err.message}`);
  process.exit(1);
}
