// Pushing file changes to the lesson pages (the inspector's file watcher): a page served with the
// X-Lab-Watch header opens a server-sent event stream (HTML standard, "Server-sent events") at
// that path for its own file, and gets one event each time the file is written. The folder is
// watched rather than the file, since editors save by writing a new file and renaming it over
// the old one, after which a watch on the old file hears nothing.
import fs from 'node:fs';
import path from 'node:path';

export const WATCH_PATH = '/.lab/watch';
export const WATCH_HEADER = 'X-Lab-Watch';
const SETTLE_MS = 50; // one event for the bursts of writes a single save makes

/** Serves one event stream for `filePath` on `res` until the page goes away. */
export function streamChanges(req, res, filePath) {
  res.writeHead(200, { 'Content-Type': 'text/event-stream; charset=utf-8', 'Cache-Control': 'no-store', Connection: 'keep-alive' });
  res.write(': watching\n\n');
  const name = path.basename(filePath);
  let timer = null;
  const watcher = fs.watch(path.dirname(filePath), (event, changed) => {
    if (changed && changed !== name) return;
    clearTimeout(timer);
    timer = setTimeout(() => res.write(`data: ${event}\n\n`), SETTLE_MS);
  });
  watcher.on('error', () => res.end());
  req.on('close', () => {
    clearTimeout(timer);
    watcher.close();
  });
}
