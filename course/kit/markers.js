// Turns a solution page into the page a student receives: every `// BEGIN SOLUTION` ...
// `// END SOLUTION` block is deleted, marker lines included. The text outside the markers is
// already the student's skeleton (a TODO comment and a placeholder line that paints magenta
// stand just before each block), so nothing is inserted.

const BEGIN = /^\s*\/\/\s*BEGIN SOLUTION\b/;
const END = /^\s*\/\/\s*END SOLUTION\b/;
// Any other mention is a typo of a marker ("//BEGIN  SOLUTION", "/* END SOLUTION */"), which
// would otherwise leak the solution into the kit silently.
const MENTION = /(BEGIN|END)\s+SOLUTION/i;

/** Error for a bad marker, naming the file and line so the author can go straight to it. */
export class MarkerError extends Error {
  constructor(file, line, message) {
    super(`markers: ${file}:${line}: ${message}`);
    this.file = file;
    this.line = line;
  }
}

/**
 * Returns { text, blocks } where text is `source` without its solution blocks and blocks the
 * number removed. Throws MarkerError on an END without BEGIN, a BEGIN inside a block, a block
 * left open at the end of the file, or a marker not written exactly as `// BEGIN SOLUTION`.
 */
export function stripSolutions(source, file = '<page>') {
  const lines = source.split('\n');
  const kept = [];
  let openedAt = null;
  let blocks = 0;
  lines.forEach((line, index) => {
    const n = index + 1;
    if (BEGIN.test(line)) {
      if (openedAt !== null)
        throw new MarkerError(file, n, `BEGIN SOLUTION inside the block opened at line ${openedAt}; blocks cannot nest`);
      openedAt = n;
    } else if (END.test(line)) {
      if (openedAt === null) throw new MarkerError(file, n, 'END SOLUTION without a BEGIN SOLUTION before it');
      openedAt = null;
      blocks += 1;
    } else if (MENTION.test(line)) {
      throw new MarkerError(file, n, 'malformed marker: write it alone on its line as "// BEGIN SOLUTION" or "// END SOLUTION"');
    } else if (openedAt === null) {
      kept.push(line);
    }
  });
  if (openedAt !== null) throw new MarkerError(file, openedAt, 'BEGIN SOLUTION is never closed by an END SOLUTION');
  return { text: kept.join('\n'), blocks };
}
