// The page around orientlab.wasm: starts the program with the URL's parameters as its options,
// keeps the canvas at its CSS size times devicePixelRatio, and offers window.orientlab (state,
// frames, screenshot) to tests and to pages that embed it. Opening files is in files.js, touch in
// touch.js, the settings kept in localStorage in settings.js.
'use strict';

// ?slide=N, ?view=NAME, ?fixed_dt=S, ?ui_scale=F: the desktop window's options of the same names.
function optionsFromUrl(search) {
  const params = new URLSearchParams(search);
  const args = [];
  for (const [name, option] of [['slide', '--slide'], ['view', '--view'], ['fixed_dt', '--fixed-dt'],
                                ['ui_scale', '--ui-scale']]) {
    if (params.has(name)) args.push(option, params.get(name));
  }
  return args;
}

const canvas = document.getElementById('canvas');
const statusLine = document.getElementById('status');

function fitCanvas() {
  const ratio = window.devicePixelRatio || 1;
  const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
  const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
  Module._orientlab_resize(width, height, ratio);
}

function takeString(pointer) {  // a malloc'ed C string from the program
  const text = UTF8ToString(pointer);
  Module._free(pointer);
  return text;
}

// PNG: CRC-32 of a chunk's type and data (ISO 3309, as zlib's crc32).
const crcTable = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; ++n) {
    let c = n;
    for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();
function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

// The PNG `png` with a tEXt chunk `keyword` = `text` inserted right after IHDR (8 + 25 bytes in).
function withTextChunk(png, keyword, text) {
  const body = new TextEncoder().encode(keyword + '\0' + text);
  const chunk = new Uint8Array(12 + body.length);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, body.length);
  chunk.set([0x74, 0x45, 0x58, 0x74], 4);  // "tEXt"
  chunk.set(body, 8);
  view.setUint32(8 + body.length, crc32(chunk.subarray(4, 8 + body.length)));
  const at = 8 + 25;
  const out = new Uint8Array(png.length + chunk.length);
  out.set(png.subarray(0, at), 0);
  out.set(chunk, at);
  out.set(png.subarray(at), at + chunk.length);
  return out;
}

function base64ToBytes(b64) {
  const s = atob(b64);
  const bytes = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
  return bytes;
}
function bytesToBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

// A data: URL of the current frame as a PNG carrying the scene as `orientlab:scene`, as the
// desktop's screenshots do (`orientlab render --from-png` draws it again).
function screenshot(withPanel) {
  if (!Module._orientlab_screenshot(withPanel ? 1 : 0)) throw new Error('orientlab: no frame to take');
  const width = Module._orientlab_screenshot_width(), height = Module._orientlab_screenshot_height();
  const rgba = HEAPU8.slice(Module._orientlab_screenshot_rgba(), Module._orientlab_screenshot_rgba() + width * height * 4);
  const scene = takeString(Module._orientlab_screenshot_json());
  const plain = document.createElement('canvas');
  plain.width = width;
  plain.height = height;
  plain.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba.buffer), width, height), 0, 0);
  const png = base64ToBytes(plain.toDataURL('image/png').split(',')[1]);
  return 'data:image/png;base64,' + bytesToBase64(withTextChunk(png, 'orientlab:scene', scene));
}

// Opens scene JSON text (untrusted: built-in meshes only), as a dropped file; throws the error if refused.
function openScene(text, source) {
  openBytes(new TextEncoder().encode(text), source);
}

// ?scene=URL: a scene JSON of the page's own origin.
async function openSceneFromUrl(search) {
  const param = new URLSearchParams(search).get('scene');
  if (!param) return;
  const url = new URL(param, window.location.href);
  if (url.origin !== window.location.origin)
    throw new Error(`?scene=${param}: only scenes of this page's own origin are opened`);
  const response = await fetch(url);
  if (!response.ok) throw new Error(`?scene=${param}: ${response.status} ${response.statusText}`);
  openScene(await response.text(), url.pathname.split('/').pop() || 'scene.json');
}

let pageReady = false;  // started, and the URL's scene (if any) opened or refused
const startTimes = {page_js: performance.now()};  // performance.now() (ms from navigation start) at each step of the start

// orientlab.wasm is fetched and compiled from here, while orientlab.js is still loading, and compiled
// as its bytes arrive (streaming: the server sends it as application/wasm, as Python's http.server
// and the usual web servers do). Emscripten's own loader would start only once orientlab.js ran.
function compileWasm() {
  const fetched = fetch('orientlab.wasm', {credentials: 'same-origin'});
  const compiled = WebAssembly.compileStreaming(fetched).catch((e) => {
    console.warn(`orientlab: orientlab.wasm compiled without streaming (${e.message}): ` +
                 'the server should send it as application/wasm');
    return fetch('orientlab.wasm', {credentials: 'same-origin'})
      .then((r) => r.arrayBuffer())
      .then((bytes) => WebAssembly.compile(bytes));
  });
  return compiled.then((module) => {
    startTimes.wasm_compiled = performance.now();
    return module;
  });
}
const wasmModule = compileWasm();

// Module.instantiateWasm: Emscripten's imports into the module compiled above.
function instantiateWasm(imports, receiveInstance) {
  wasmModule
    .then((module) => WebAssembly.instantiate(module, imports).then((instance) => {
      startTimes.wasm_instantiated = performance.now();
      receiveInstance(instance, module);
    }))
    .catch((e) => {
      console.error('orientlab: orientlab.wasm did not start: ' + e.message);
      statusLine.textContent = 'orientlab could not start: ' + e.message;
    });
  return {};  // (asynchronous: the exports come through receiveInstance)
}

var Module = {
  canvas: canvas,
  arguments: optionsFromUrl(window.location.search),
  print: (text) => console.log(text),
  printErr: (text) => console.warn(text),
  instantiateWasm: instantiateWasm,
  preRun: [restoreSettings],
  onRuntimeInitialized: () => {
    startTimes.runtime_ready = performance.now();  // the file system and static constructors done
    statusLine.remove();
    callMain(Module.arguments);
    startTimes.main_returned = performance.now();
    fitCanvas();
    acceptFiles();
    acceptTouch();
    new ResizeObserver(fitCanvas).observe(canvas);
    window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', fitCanvas);
    canvas.focus();
    openSceneFromUrl(window.location.search)
      .catch((e) => {
        console.warn('orientlab: ' + e.message);
        showMessage(e.message);
      })
      .finally(() => { pageReady = true; });
  },
};

window.orientlab = {
  state: () => JSON.parse(takeString(Module._orientlab_state_json())),
  ready: () => pageReady,
  frames: () => Module._orientlab_frames(),
  screenshot: screenshot,
  openScene: openScene,
  // For benchmarks: ms from navigation start to each step of the start, in order: page_js,
  // wasm_compiled, wasm_instantiated, runtime_ready, context, renderer, imgui, main_returned,
  // first_frame_built, first_frame; the frames' intervals and their time in the program (p50/p95/p99, ms).
  startTimes: () => Object.assign({}, startTimes, JSON.parse(takeString(Module._orientlab_start_marks_json()))),
  frameStats: () => JSON.parse(takeString(Module._orientlab_frame_stats_json())),
};
