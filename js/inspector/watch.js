// Watching the page's file: saving it in an editor reloads the shaders within a second or two,
// exactly as the Reload shaders button does (the shaders' reload: camera, files and controls
// kept). Two ways, so the server's log stays readable (a 404 the student needs must not drown):
// - pushed: a server that says it can (the `X-Lab-Watch` header on the page: `npm start`)
//   sends a server-sent event (HTML standard, "Server-sent events") when the file changes;
// - polled: any other (python3 -m http.server) gets at most one conditional request every
//   POLL_MS while the tab is visible (Page Visibility), and one at once when the tab gets focus;
//   `cache: 'no-cache'` (Fetch standard, RequestCache) revalidates, so an unchanged file is a
//   304. Last-Modified counts whole seconds (RFC 9110, 8.8.2): every FULL_EVERY-th poll fetches
//   the file whole, or a second save within the same second could go unseen.
// A file:// page cannot fetch itself, so there the watcher says so instead.

export const POLL_MS = 1000;
const FULL_EVERY = 10;
/** The response header by which a server offers to push changes: its value is the events' path. */
export const WATCH_HEADER = 'X-Lab-Watch';

/**
 * Whether a page watches its file unless the URL says (watch=0|1): yes for a student's tab; no
 * in a browser under remote control (navigator.webdriver, W3C WebDriver section 7: the tests,
 * the grader, the benchmarks) or in a frame (the hand-in page's checks), which must draw the
 * file as it was when they opened it.
 */
export const watchByDefault = (win = globalThis) => !win.navigator?.webdriver && win.top === win;

const read = (url, cache) =>
  fetch(url, { cache }).then(async (r) => (r.ok ? { text: await r.text(), push: r.headers.get(WATCH_HEADER) } : null));

/**
 * reload(): the page's Reload shaders; say(key): shows a notice (i18n key). Returns update(on),
 * to call when the `watch` key changes, stop(), and mode() ('push' | 'poll' | 'off').
 */
export function createWatcher({ reload, say, url = () => location.href, fetchFile = read }) {
  let on = false;
  let timer = null;
  let events = null;
  let last = null;
  let busy = false;
  let polls = 0;

  /** Reads the file; reloads when its text changed since the last read. */
  async function check(cache) {
    if (busy) return;
    busy = true;
    try {
      const got = await fetchFile(url(), cache);
      if (!on || !got) return; // a failed fetch (server stopped) changes nothing
      if (last !== null && got.text !== last) await reload();
      last = got.text;
      if (got.push && !events) listen(got.push);
    } catch {
      // The server is gone for a moment (restarting): try again later.
    } finally {
      busy = false;
    }
  }

  function schedule() {
    clearTimeout(timer);
    timer = on && !events ? setTimeout(tick, POLL_MS) : null;
  }
  async function tick() {
    if (document.visibilityState === 'visible') await check(++polls % FULL_EVERY === 0 ? 'no-store' : 'no-cache');
    schedule();
  }
  const now = () => {
    if (!on || events || document.visibilityState !== 'visible') return;
    clearTimeout(timer);
    tick();
  };

  function listen(path) {
    const target = new URL(path, location.href);
    target.searchParams.set('path', new URL(url()).pathname);
    events = new EventSource(target);
    clearTimeout(timer);
    events.onmessage = () => check('no-store');
    events.onerror = () => {
      // Closed for good (the server refused): back to polling. Otherwise it reconnects itself.
      if (events?.readyState !== EventSource.CLOSED) return;
      events = null;
      schedule();
    };
  }

  function stop() {
    on = false;
    clearTimeout(timer);
    timer = null;
    events?.close();
    events = null;
    last = null;
    window.removeEventListener('focus', now);
    document.removeEventListener('visibilitychange', now);
  }

  return {
    update(want) {
      if (!want) return stop();
      if (location.protocol === 'file:') {
        say('watchFile');
        return stop();
      }
      if (on) return undefined;
      on = true;
      window.addEventListener('focus', now);
      document.addEventListener('visibilitychange', now);
      tick();
      return undefined;
    },
    stop,
    mode: () => (!on ? 'off' : events ? 'push' : 'poll'),
  };
}
