// The one extension point of the lab (README, "Extending a page"): code that is not part of the
// student kit — the research room's accuracy and speed variants (research/page/plugin.js) —
// plugs into a running page through it, so the shipped layer holds no variant of a lesson.
//
// A plugin is a module whose default export is
//   { name, keys: { key: row of js/keys.js, with `apply` a function and `lessons` the lessons
//     that offer it }, folders: { name: { en, es } }, strings: { en: {}, es: {} },
//     install(host) }
// Tools load one before the page starts by setting `window.labPlugins = ['/research/page/plugin.js']`
// in an init script (infra/open-page.js), so its keys are read from the URL like the page's
// own; `lab.extend(plugin)` installs one into a page already running.

/** The plugins an init script asked for, imported. */
export async function requestedPlugins(list = globalThis.labPlugins ?? []) {
  const modules = await Promise.all(list.map((url) => import(new URL(url, location.href).href)));
  return modules.map((m) => m.default);
}

/**
 * Adds a plugin's rows, folders and strings to a page's tables (in place) and checks them:
 * a key that clashes with the page's, or a row without a handler, is an error naming it.
 */
export function mergePlugin(plugin, { rows, folders, strings, lesson }) {
  if (!plugin?.name || typeof plugin.install !== 'function') {
    throw new Error('plugins: a plugin exports default { name, keys, install(host) }');
  }
  const offered = [];
  for (const [key, row] of Object.entries(plugin.keys ?? {})) {
    if (rows[key]) throw new Error(`plugins: ${plugin.name} declares '${key}', which the page already has; rename it`);
    if (typeof row.apply !== 'function') throw new Error(`plugins: ${plugin.name}: key '${key}' needs an apply(key) function`);
    rows[key] = row;
    if (!row.lessons || row.lessons.includes(lesson)) offered.push(key);
  }
  Object.assign(folders, plugin.folders ?? {});
  for (const [lang, table] of Object.entries(plugin.strings ?? {})) Object.assign((strings[lang] ??= {}), table);
  return offered;
}
