// Changing the page state: lab.set(), lab.reset(), a panel control and a dropped file all come
// through here. A value is checked against its row (the table of keys), stored, and handed to the
// row's apply function, in the order of the rows; a key whose application fails (a mesh that
// does not load, say) goes back to the value on screen, so the state, the panel and the address
// always describe what is drawn. A row with `readAt` instead of `apply` is only stored: the
// frame (or the page's start) reads it.

/**
 * Checks one value of `rows[key]`; returns it (clamped to the slider range) or throws naming the
 * key. The one check of a value, whether it comes from the URL, lab.set or the panel.
 */
export function checkValue(rows, key, value) {
  const row = rows[key];
  if (!row) throw new Error(`params: unknown parameter '${key}' (known: ${Object.keys(rows).join(', ')})`);
  if (row.min !== undefined) {
    if (!Number.isFinite(value)) throw new Error(`params: ${key} must be a number, got '${value}'`);
    return Math.min(row.max, Math.max(row.min, value));
  }
  if (row.values && !row.values.includes(value)) {
    throw new Error(`params: ${key} must be one of ${row.values.join(', ')}, got '${value}'`);
  }
  if (row.length && !(Array.isArray(value) && value.length === row.length && value.every(Number.isFinite))) {
    throw new Error(`params: ${key} must be ${row.length} numbers separated by commas, e.g. 0,0,5`);
  }
  if (row.check && !row.check(value)) throw new Error(`params: ${key} must be ${row.expected}`);
  return value;
}

/**
 * schema: createSchema's (its rows are the page's, read live); page: what the rows' apply
 * functions are given; state: the page state (mutated in place); pageDefaults:
 * the page's; after(): redraws the panel; render(): a Promise of a frame.
 */
export function createStateControl({ schema, page, state, pageDefaults, after, render }) {
  const { rows } = schema;
  const fromFile = new Set(); // keys holding a student's file: not expressible in the URL
  let urlTimer = null;

  function updateUrl() {
    clearTimeout(urlTimer);
    urlTimer = setTimeout(() => {
      const shown = Object.fromEntries(Object.entries(state).filter(([k]) => !fromFile.has(k)));
      const query = schema.format(shown, pageDefaults);
      history.replaceState(null, '', query ? `?${query}` : location.pathname);
    }, 100);
  }

  const applied = {}; // key -> the last value that took: what the screen shows

  /**
   * Waits for `key`'s row to apply; if it refused the change, the key goes back to what the
   * screen shows (the last value that took, else `previous`), and a student's file stays out of
   * the URL. A row that is only read takes any checked value.
   */
  async function settle(key, value, previous, wasFile, file) {
    const took = rows[key].readAt ? true : await rows[key].apply(page, key, file);
    if (took === true) applied[key] = value;
    // Only undo our own value: a newer change of the key may have landed meanwhile.
    if (took === false && state[key] === value) {
      state[key] = key in applied ? applied[key] : previous;
      if (wasFile) fromFile.add(key);
    }
    return took;
  }

  /**
   * Applies `values` (key -> checked value): every value is in the state before any row applies
   * (a row may read another key of the same change), the rows start applying in row order,
   * and one frame is drawn after them all, unless `draw` is false: then the caller draws (a
   * tool's lab.snapshot() right after), and the frame nobody would see is not drawn first.
   */
  async function applyAll(values, { draw = true } = {}) {
    const keys = Object.keys(rows).filter((k) => k in values);
    const before = keys.map((k) => ({ previous: state[k], wasFile: fromFile.delete(k) }));
    for (const k of keys) state[k] = values[k];
    const results = await Promise.all(keys.map((k, i) => settle(k, values[k], before[i].previous, before[i].wasFile)));
    after();
    updateUrl();
    if (draw) await render();
    return Object.fromEntries(keys.map((k, i) => [k, results[i] !== false]));
  }

  /** Checks every value first, so one bad key changes nothing. */
  function checked(params) {
    return Object.fromEntries(
      Object.entries(params).map(([key, raw]) => {
        const row = rows[key];
        if (!row) throw new Error(`lab.set: unknown key '${key}' (known: ${Object.keys(rows).join(', ')})`);
        return [key, checkValue(rows, key, typeof raw === 'string' ? row.parse(raw) : raw)];
      }),
    );
  }

  return {
    fromFile,
    updateUrl,
    /** Same keys and values as the URL (strings or values); settles after the frame. options: { draw }. */
    set: (params, options) => applyAll(checked(params), options),
    /** Every key back to the page's defaults (start-only keys stay), then `params`. options: { draw }. */
    reset(params = {}, options = {}) {
      const wanted = { ...schema.defaults(pageDefaults), ...checked(params) };
      const changed = {};
      for (const [key, value] of Object.entries(wanted)) {
        if (rows[key].readAt === 'start') continue;
        const same =
          value === state[key] || (value !== null && state[key] !== null && rows[key].format(value) === rows[key].format(state[key]));
        if (!same || fromFile.has(key)) changed[key] = value;
      }
      return applyAll(changed, options);
    },
    /**
     * Applies `keys` as the state holds them: the page's start, rows added to a running page, the
     * keys of the uniforms new shaders declare. options: { draw }.
     */
    applyKeys: (keys, options) => applyAll(Object.fromEntries(keys.map((k) => [k, state[k]])), options),
    /** A student's file into a slot (mesh, texture, normalMap), as a drop does. */
    async loadFile(slot, file) {
      const previous = state[slot];
      const wasFile = fromFile.has(slot);
      state[slot] = file.name;
      if ((await settle(slot, file.name, previous, wasFile, file)) === true) fromFile.add(slot);
      after();
      updateUrl();
      await render();
    },
  };
}
