// One browser per engine for the test modules an entry file runs in one process (tests/lessons/,
// the Firefox files of tests/engines/, the accuracy goals with the geometry pass), so that each engine is launched once for all of them
// rather than once a file: a launch, Firefox's above all, costs more than most of their tests
// (bench RESULTS, "Test suite"). The engine's own session (the repository served as it is)
// owns the browser; a session with another root or import map is a server on that browser
// (startLab's `browser`). Each module opens and closes its own pages; the entry file closes the
// sessions after the last test.
import { REPO_ROOT, startLab } from '../../infra/browser.js';

const sessions = new Map(); // key -> Promise of a session
const keyOf = (engine, root, imports) => JSON.stringify([engine, root, imports]);

/**
 * sharedLab({ engine, root, imports }) -> Promise of startLab's session for them, started on
 * first use; sharedLab({ engine }) is the one that owns the engine's browser (its close() closes it).
 */
export function sharedLab({ engine = 'chromium', root = REPO_ROOT, imports = null } = {}) {
  const own = keyOf(engine, REPO_ROOT, null);
  if (!sessions.has(own)) sessions.set(own, startLab({ engine }));
  const key = keyOf(engine, root, imports);
  if (!sessions.has(key))
    sessions.set(
      key,
      sessions.get(own).then(({ browser }) => startLab({ engine, root, imports, browser })),
    );
  return sessions.get(key);
}

/** Closes every session started: those served on an owner's browser first, then the owners. */
export async function closeSharedLabs() {
  const entries = [...sessions.entries()];
  sessions.clear();
  const owners = new Set(['chromium', 'firefox'].map((engine) => keyOf(engine, REPO_ROOT, null)));
  for (const [, session] of [...entries.filter(([k]) => !owners.has(k)), ...entries.filter(([k]) => owners.has(k))])
    await session.then((s) => s.close()).catch(() => {}); // a session that failed to start failed its tests already
}
