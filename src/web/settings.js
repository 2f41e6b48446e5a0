// What the desktop keeps in ~/.config/orientlab/settings.json (the UI scale chosen with Ctrl +/−), kept
// in the browser's localStorage. The stored text is put where the desktop's settings reader looks
// (app/settings.cpp, $HOME in Emscripten's file system) before the program starts, so it is read as
// on the desktop: anything malformed is ignored with a console warning and the defaults are used. What
// the program saves there is copied back to localStorage.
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

// Which settings file is there now: the program saves by renaming a new file over it (a new inode).
function settingsFileVersion() {
  try {
    const st = FS.stat(kSettingsFile);
    return `${st.ino}:${st.mtime.getTime()}`;
  } catch (e) {
    return null;  // none yet
  }
}

// After every animation frame: the settings file, when the program wrote it anew, into localStorage.
function keepSettings() {
  const store = storage();
  if (!store) return;
  let kept = settingsFileVersion();  // what was restored needs no copy back
  const copy = () => {
    const version = settingsFileVersion();
    if (version !== null && version !== kept) {
      kept = version;
      try {
        store.setItem(kSettingsKey, FS.readFile(kSettingsFile, {encoding: 'utf8'}));
      } catch (e) {
        console.warn('orientlab: settings not kept (' + e.message + ')');
      }
    }
    requestAnimationFrame(copy);
  };
  requestAnimationFrame(copy);
}
