// Adding rows of another room to a lesson page, from outside it: the research entry (index.js)
// installs its plugin this way before the page starts, and lab.extend(plugin) installs one into a
// page already running. The page is js/lab.js's createLab() result: its rows, folders, strings,
// state and parts; the shipped layer knows nothing of plugins.
//
// A plugin is { name, keys: { key: row as in js/keys.js, with `apply(page, key)` and `lessons`,
// the lessons that offer it }, folders: { name: { en, es } }, strings: { en: {}, es: {} },
// install(page) }.

/**
 * Adds a plugin's rows, folders and strings to a page's tables (in place) and checks them: a key
 * that clashes with the page's, or a row without an apply function, is an error naming it.
 * Returns the keys the page's lesson offers (its panel shows them).
 */
export function mergePlugin(plugin, { rows, folders, strings, lesson }) {
  if (!plugin?.name || typeof plugin.install !== 'function') {
    throw new Error('research extend: a plugin exports default { name, keys, install(page) }');
  }
  const offered = [];
  for (const [key, row] of Object.entries(plugin.keys ?? {})) {
    if (rows[key]) throw new Error(`research extend: ${plugin.name} declares '${key}', which the page already has; rename it`);
    if (typeof row.apply !== 'function')
      throw new Error(`research extend: ${plugin.name}: key '${key}' needs an apply(page, key) function`);
    rows[key] = row;
    if (!row.lessons || row.lessons.includes(lesson)) offered.push(key);
  }
  Object.assign(folders, plugin.folders ?? {});
  for (const [lang, table] of Object.entries(plugin.strings ?? {})) Object.assign((strings[lang] ??= {}), table);
  return offered;
}

/** Installs `plugin` into `page`: its keys join the schema and take their URL values. Returns its keys. */
export function installPlugin(page, plugin) {
  const offered = mergePlugin(plugin, { rows: page.rows, folders: page.folders, strings: page.strings, lesson: page.config.lesson });
  const fromUrl = page.schema.parse(page.search, page.pageDefaults).state;
  const keys = Object.keys(plugin.keys ?? {});
  for (const key of keys) page.state[key] = fromUrl[key];
  page.panelKeys.push(...offered);
  plugin.install(page);
  return keys;
}

/** lab.extend(plugin) of a started page: installs it, applies its keys, rebuilds the panel. */
export const extender = (page) => async (plugin) => {
  await page.control.applyKeys(installPlugin(page, plugin));
  page.buildPanel();
};
