// Which of the paths given to the grader are hand-in files: each file named, and the files in
// each folder named, MAX_DEPTH deep (dotfiles left out), in name order, each once. What a file
// holds is not looked at here: one that is no hand-in gets its row, with the reason, when it is opened.
import fs from 'node:fs';
import path from 'node:path';

const MAX_DEPTH = 3; // Moodle's download nests each submission in a folder of its own

/** The hand-in files named by `inputs` (files, or folders searched MAX_DEPTH deep), sorted. */
export function listHandins(inputs) {
  const found = [];
  const walk = (dir, depth) => {
    for (const entry of fs.readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
      if (entry.name.startsWith('.')) continue;
      const full = path.join(dir, entry.name);
      if (entry.isFile()) found.push(full);
      else if (entry.isDirectory() && depth < MAX_DEPTH) walk(full, depth + 1);
    }
  };
  for (const input of inputs) {
    const stat = fs.lstatSync(input, { throwIfNoEntry: false });
    if (!stat) throw new Error(`handins: ${input} does not exist; pass hand-in zips or folders of them`);
    if (stat.isDirectory()) walk(input, 1);
    else if (stat.isFile()) found.push(input);
    else throw new Error(`handins: ${input} is neither a file nor a folder`);
  }
  return [...new Set(found.map((f) => path.resolve(f)))];
}
