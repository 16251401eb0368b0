// The page state as the URL carries it (README, "Test API"), over the table of keys (KEYS)
// (or a page's own copy of it, with rows another entry added). No DOM, so Node tests import it.
import { KEYS } from './keys.js';
import { toUniform } from './apply.js';
import { checkValue } from './state.js';

/**
 * A schema over `rows` (key -> row of KEYS). Returns the functions that read, check and
 * write state with exactly those keys.
 */
export function createSchema(rows = KEYS) {
  /** Checks one value; returns it (clamped to the slider range) or throws naming the key. */
  const validate = (key, value) => checkValue(rows, key, value);

  /** A value from the URL (string) or from a caller (already typed), checked. */
  const read = (key, raw) => validate(key, typeof raw === 'string' && rows[key] ? rows[key].parse(raw) : raw);

  /** Every key at its default, then the page's own defaults. */
  function defaults(pageDefaults = {}) {
    const state = Object.fromEntries(Object.entries(rows).map(([key, row]) => [key, row.default]));
    for (const [key, value] of Object.entries(pageDefaults)) if (key in rows) state[key] = value;
    return state;
  }

  /**
   * Reads a query string into a state: defaults, the page's defaults, then the URL. Keys this
   * schema does not know go to `unknown` and bad values to `problems`, rather than throwing, so
   * a mistyped address still opens the page.
   */
  function parse(search, pageDefaults = {}) {
    const state = defaults(pageDefaults);
    const problems = [];
    const unknown = [];
    for (const [key, raw] of new URLSearchParams(search)) {
      if (!rows[key]) {
        unknown.push(key);
        continue;
      }
      try {
        state[key] = read(key, raw);
      } catch (error) {
        problems.push(`${error.message}; '${raw}' ignored`);
      }
    }
    return { state, problems, unknown };
  }

  /** Query string holding the keys whose values differ from the page's defaults. */
  function format(state, pageDefaults = {}) {
    const query = new URLSearchParams();
    for (const [key, row] of Object.entries(rows)) {
      if (!(key in state)) continue;
      const base = key in pageDefaults ? pageDefaults[key] : row.default;
      const value = state[key];
      if (value === null || value === undefined) continue;
      if (row.format(value) !== (base === null ? null : row.format(base))) query.set(key, row.format(value));
    }
    return query.toString();
  }

  const isDefault = (key, value) => rows[key].format(value) === rows[key].format(rows[key].default);

  return { rows, validate, read, defaults, parse, format, isDefault };
}

/** Value the shader receives for key's value held in slider units (for tools; the page uses toUniform). */
export function uniformValue(key, value, rows = KEYS) {
  return toUniform(rows[key], value);
}

// The schema of the shipped layer alone (what Node tests and the course tools read).
const base = createSchema(KEYS);
export const { validate, defaults } = base;
export const formatParams = base.format;
/** The base schema's parse, with unknown keys reported as problems (as the page reports them). */
export function parseParams(search, pageDefaults = {}) {
  const { state, problems, unknown } = base.parse(search, pageDefaults);
  return { state, problems: [...problems, ...unknown.map((k) => `params: unknown parameter '${k}' ignored`)], unknown };
}
