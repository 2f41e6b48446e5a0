// What the desktop keeps in ~/.config/orientlab/settings.json (the UI scale chosen with Ctrl +/−), kept
// in the browser's localStorage. The stored text is put where the desktop's settings reader looks
// (app/settings.cpp, $HOME in Emscripten's file system) before the program starts, so it is read as
// on the desktop: anything malformed is ignored with a console warning and the defaults are used. What
// the program saves there is copied back to localStorage when it saves.
'use strict';

const kSettingsKey = 'orientlab.settings';
const kSettingsFile = '/home/web_user/.config/orientlab/settings.json';  // Emscripten's HOME
const kMaxSettingsBytes = 64 * 1024;  // a settings file is a few lines

function storage() {  // null where the page may not use localStorage (a sandboxed frame, storage off)
  try {
    return window.localStorage;
  } catch (e) {
    console.warn('orientlab: settings are not kept (' + e.message + ')');
    return null;
  }
}

// Module.preRun: the stored settings, if any, into the desktop's settings file.
function restoreSettings() {
  const store = storage();
  const text = store && store.getItem(kSettingsKey);
  if (text === null || text === undefined) return;
  if (text.length > kMaxSettingsBytes) {
    console.warn(`orientlab: localStorage ${kSettingsKey}: ignored (${text.length} characters, over ${kMaxSettingsBytes})`);
    return;
  }
  FS.mkdirTree(kSettingsFile.slice(0, kSettingsFile.lastIndexOf('/')));
  FS.writeFile(kSettingsFile, text);
}

// Called by the program (page_api.cpp) after a frame in which its settings changed, which it saved in
// the desktop's settings file: that file into localStorage. Nothing is looked at in other frames.
function keepSettingsFile() {
  let text;
  try {
    text = FS.readFile(kSettingsFile, {encoding: 'utf8'});
  } catch (e) {
    return;  // not saved: the program says why on the page
  }
  const store = storage();
  if (!store) return;
  try {
    store.setItem(kSettingsKey, text);
  } catch (e) {
    console.warn('orientlab: settings not kept (' + e.message + ')');
  }
}
