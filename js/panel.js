// The control panel (lil-gui), derived from the rows of the state keys: each page
// shows the keys it lists, in their folders and in row order, with the row's label and tooltip.
// Controllers are bound to a copy of the state, so a change the page refuses (the state's check) is
// undone on the panel too: `set({ key: value })` asks for a change, and `refresh()` copies the
// state back and redraws the panel (after lab.set, a drop, a refused load).

import GUI from 'lil-gui';
import { MESHES, TEXTURES, NORMAL_MAPS, CUBE_MAPS, fileName } from './assets.js';

// Buttons of the tools folder: always there, they call the page's actions.
const ACTIONS = ['reloadShaders', 'frameMesh', 'screenshot', 'handin'];
// Loader buttons come right after the choice they load into.
const LOADERS = { mesh: 'loadObj', texture: 'loadTexture', normalMap: 'loadNormalMap' };
const LISTS = { texture: TEXTURES, normalMap: NORMAL_MAPS, envMap: CUBE_MAPS };

function choices(key, row, { t, lang, debugViews, inspectChoices }) {
  const offered = inspectChoices?.(key);
  if (offered) return offered;
  if (key === 'debugView') return Object.fromEntries(debugViews.map((v) => [t(`view_${v}`), v]));
  if (key === 'mesh') return Object.fromEntries(MESHES.map((m) => [m, m]));
  if (row.values) return Object.fromEntries(row.values.map((v) => [row.valueLabels?.[v]?.[lang] ?? String(v), v]));
  return { [t('none')]: 'none', ...Object.fromEntries(LISTS[key].map((p) => [fileName(p), p])) };
}

function addControl(folder, key, row, state, options) {
  if (options.inspectChoices?.(key)) return folder.add(state, key, choices(key, row, options));
  if (row.min !== undefined) return folder.add(state, key, row.min, row.max, row.log2 ? 0.1 : 0.01);
  if (typeof row.default === 'boolean') return folder.add(state, key);
  // A text row with nothing to choose from is a text field (the inspector's range).
  if (!row.values && !LISTS[key] && key !== 'mesh' && key !== 'debugView') return folder.add(state, key);
  return folder.add(state, key, choices(key, row, options));
}

/**
 * Builds the panel. rows: the page's schema rows; folders: folder name -> { en, es } title;
 * keys: the keys this page shows; lang, t: the language and translator; set({ key: value })
 * when a control asks for a value (the state control's); onLoad(key) when a loader button is pressed; actions: the tools'
 * functions; debugViews: the views the page offers. Every control has a tooltip.
 * inspector: { keys, choices(key) (a key's dropdown, or null), status (an element shown in the
 * folder), onOpen() } (js/inspector/): its folder is on every page, closed until opened or a
 * variable is chosen, and its dropdowns follow the shader (setChoices).
 */
export function createPanel({ rows, folders, keys, state, lang, t, set, onLoad, actions, debugViews, inspector = null }) {
  const gui = new GUI({ title: document.title });
  const shown = { ...state };
  const listed = new Set(keys);
  if (debugViews.length > 1) listed.add('debugView');
  for (const key of inspector?.keys ?? []) if (rows[key]) listed.add(key);
  const inspectChoices = inspector?.choices;
  const folderOf = {};
  const label = (controller, name, title, tip) => {
    controller.name(title);
    controller.domElement.dataset.key = name;
    controller.domElement.title = tip;
  };

  for (const [folderName, title] of Object.entries(folders)) {
    const inFolder = Object.keys(rows).filter((k) => rows[k].folder === folderName && listed.has(k));
    if (folderName === 'tools') inFolder.push(...ACTIONS);
    if (inFolder.length === 0) continue;
    const folder = gui.addFolder(title[lang] ?? title.en);
    for (const key of inFolder) {
      if (ACTIONS.includes(key)) {
        label(folder.add(actions, key), key, t(key), t(`tip_${key}`));
        continue;
      }
      folderOf[key] = folder;
      addRow(folder, key);
      const loader = LOADERS[key];
      if (loader) label(folder.add({ [loader]: () => onLoad(key) }, loader), loader, t(loader), t(`tip_${loader}`));
    }
    if (folderName === 'inspect' && inspector) {
      folder.$children.appendChild(inspector.status);
      if (!state.inspect) folder.close();
      folder.onOpenClose((f) => !f._closed && inspector.onOpen());
    }
  }

  function addRow(folder, key) {
    const row = rows[key];
    const controller = addControl(folder, key, row, shown, { t, lang, debugViews, inspectChoices });
    label(controller, key, row.label[lang] ?? row.label.en, row.tip[lang] ?? row.tip.en);
    controller.onChange((value) => set({ [key]: value }));
    return controller;
  }

  return {
    gui,
    refresh() {
      Object.assign(shown, state);
      gui.controllersRecursive().forEach((c) => c.updateDisplay());
    },
    /** Rebuilds the inspector's controls, in row order, with the dropdowns it offers now. */
    setChoices() {
      const keys = (inspector?.keys ?? []).filter((k) => folderOf[k]);
      if (keys.length === 0) return;
      const folder = folderOf[keys[0]];
      for (const c of [...folder.controllers]) if (keys.includes(c.property)) c.destroy();
      Object.assign(shown, state);
      for (const key of keys) addRow(folder, key);
      folder.$children.appendChild(inspector.status);
    },
    destroy: () => gui.destroy(),
  };
}
