// Opening a scene JSON or an orientlab PNG in the page: dropped anywhere on it, or picked with the
// toolbar's button. Both go through orientlab_open_file, the one untrusted-input path (as ?scene=URL):
// the desktop's scene reader, the PNG's orientlab:scene chunk read in C++, built-in meshes only. A file
// refused leaves the scene as it was and says why on the page.
'use strict';

// The desktop's limit on a PNG it reads (image::kMaxPngBytes): checked before the file is read at all.
const kMaxOpenBytes = 256 * 1024 * 1024;

const messageLine = document.getElementById('message');

function showMessage(text) {
  messageLine.textContent = text;
  messageLine.hidden = !text;
}

// Opens the file's bytes (a Uint8Array) named `name`; throws the program's error if refused.
function openBytes(bytes, name) {
  const at = Module._malloc(Math.max(1, bytes.length));
  if (!at) throw new Error(`${name}: out of memory`);
  try {
    HEAPU8.set(bytes, at);
    const error = takeString(Module.ccall('orientlab_open_file', 'number', ['number', 'number', 'string'],
                                          [at, bytes.length, name]));
    if (error) throw new Error(error);
  } finally {
    Module._free(at);
  }
}

// A File from a drop or the file button: opened, or its error shown (and warned in the console).
async function openFile(file) {
  try {
    if (file.size > kMaxOpenBytes) throw new Error(`${file.name}: ${file.size} bytes, over the limit of ${kMaxOpenBytes}`);
    openBytes(new Uint8Array(await file.arrayBuffer()), file.name);
    showMessage('');
  } catch (e) {
    console.warn('orientlab: ' + e.message);
    showMessage(e.message);
  }
  canvas.focus();  // the keys act on the demo again
}

function acceptFiles() {
  const picker = document.getElementById('open-file');
  picker.addEventListener('change', () => {
    if (picker.files.length) openFile(picker.files[0]);
    picker.value = '';  // the same file picked again opens again
  });
  document.addEventListener('dragover', (event) => {
    event.preventDefault();
    event.dataTransfer.dropEffect = 'copy';
    document.body.classList.add('dropping');
  });
  document.addEventListener('dragleave', () => document.body.classList.remove('dropping'));
  document.addEventListener('drop', (event) => {
    event.preventDefault();
    document.body.classList.remove('dropping');
    const files = event.dataTransfer.files;
    if (files.length !== 1) showMessage(`drop one scene JSON or orientlab PNG (${files.length} files were dropped)`);
    else openFile(files[0]);
  });
  messageLine.addEventListener('click', () => showMessage(''));
}
