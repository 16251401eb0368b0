// The one time limit of every step that waits on a browser: a page whose lab.ready never settles,
// a GPU process that hangs on a student's endless loop (the grader's render workers), a browser
// that does not answer close(). The caller says what it was doing, so the failure names the step
// instead of hanging the test or the grading.

/** Thrown when a step does not finish within its time limit. */
export class PageTimeout extends Error {
  constructor(what, ms) {
    super(`${what} did not finish within ${(ms / 1000).toFixed(1)} s`);
    this.name = 'PageTimeout';
  }
}

/**
 * `promise`, or a PageTimeout naming `what` after `ms`. The timer is cleared when the promise
 * settles and never keeps Node alive on its own, so a bounded close() at exit costs no wait.
 */
export function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new PageTimeout(what, ms)), ms);
    timer.unref?.();
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/** Waits for `promise` at most `ms`, whatever it does: for a close() that may never answer. */
export function settleWithin(promise, ms) {
  return withTimeout(Promise.resolve(promise), ms, 'close').then(
    () => {},
    () => {},
  );
}
