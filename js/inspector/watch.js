// Watching the page's file: saving it in an editor reloads the shaders within a second, exactly
// as the Reload shaders button does (js/shaders.js reload: camera, files and controls kept). The
// page's own file is fetched with `cache: 'no-store'` (Fetch standard, RequestCache) every
// POLL_MS while the tab is visible (Page Visibility: a hidden tab polls nothing) and compared
// with the last text. A file:// page cannot fetch itself, so there the watcher says so instead.

export const POLL_MS = 500;

/**
 * Whether a page watches its file unless the URL says (watch=0|1): yes for a student's tab; no
 * in a browser under remote control (navigator.webdriver, W3C WebDriver section 7: the tests,
 * the grader, the benchmarks) or in a frame (the hand-in page's checks), which must draw the
 * file as it was when they opened it.
 */
export const watchByDefault = (win = globalThis) => !win.navigator?.webdriver && win.top === win;

/**
 * reload(): the page's Reload shaders; say(key): shows a notice (i18n key). Returns update(on),
 * to call when the `watch` key changes, and stop().
 */
export function createWatcher({
  reload,
  say,
  url = () => location.href,
  fetchText = (u) => fetch(u, { cache: 'no-store' }).then((r) => (r.ok ? r.text() : null)),
}) {
  let timer = null;
  let last = null;
  let busy = false;

  async function poll() {
    if (busy || document.visibilityState !== 'visible') return;
    busy = true;
    try {
      const text = await fetchText(url());
      // The first answer is the baseline; a failed fetch (server stopped) changes nothing.
      if (text !== null && last !== null && text !== last) await reload();
      if (text !== null) last = text;
    } catch {
      // The server is gone for a moment (restarting): try again at the next tick.
    } finally {
      busy = false;
    }
  }

  function stop() {
    clearInterval(timer);
    timer = null;
    last = null;
  }

  return {
    update(on) {
      if (!on) return stop();
      if (location.protocol === 'file:') {
        say('watchFile');
        return stop();
      }
      if (timer === null) {
        timer = setInterval(poll, POLL_MS);
        poll();
      }
      return undefined;
    },
    stop,
  };
}
