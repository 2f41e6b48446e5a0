// Touch on the canvas, turned into the mouse events the program already reads (Emscripten's GLFW →
// ImGui → app/input.cpp), so a finger does what the mouse does: one finger is the left button (the
// arcball), two fingers the right button at their midpoint (orbit) and their spread the wheel (zoom).
'use strict';

// Emscripten's GLFW hands a wheel event's deltaY to GLFW's scroll callback as it is: the browser's sign
// (down positive) and unit (pixels, 100 a notch), where GLFW means notches with up positive. Wheel
// events are turned into notches here; `forwarding` lets the turned event through.
let forwarding = false;
function wheel(notches, x, y) {
  forwarding = true;
  try {
    canvas.dispatchEvent(new WheelEvent('wheel', {deltaY: notches, deltaMode: 0, clientX: x, clientY: y,
                                                  bubbles: true, cancelable: true}));
  } finally {
    forwarding = false;
  }
}
function onWheel(event) {
  if (forwarding || event.target !== canvas) return;
  event.stopPropagation();
  event.preventDefault();
  const perNotch = [100, 3, 1][event.deltaMode] || 100;  // pixels, lines or pages in a notch
  wheel(-event.deltaY / perNotch, event.clientX, event.clientY);
}

function mouse(type, button, x, y) {
  canvas.dispatchEvent(new MouseEvent(type, {button: button, clientX: x, clientY: y, bubbles: true, cancelable: true}));
}

// The program zooms by 0.9 a notch (app/input.cpp): fingers spreading by `ratio` zoom in by as much.
const kZoomPerNotch = 1 / 0.9;

const touch = {button: -1, x: 0, y: 0, spread: 0};  // the button held, the point it is at, the fingers' spread

function fingers(event) {
  const list = Array.from(event.touches).slice(0, 2);
  const x = list.reduce((s, t) => s + t.clientX, 0) / Math.max(1, list.length);
  const y = list.reduce((s, t) => s + t.clientY, 0) / Math.max(1, list.length);
  const spread = list.length === 2 ? Math.hypot(list[0].clientX - list[1].clientX, list[0].clientY - list[1].clientY) : 0;
  return {count: list.length, x, y, spread};
}

function onTouch(event) {
  if (event.target !== canvas) return;
  event.stopPropagation();  // Emscripten's GLFW reads touches as presses of no button
  event.preventDefault();   // and no mouse events are made up from them
  const now = fingers(event);
  const button = now.count === 0 ? -1 : now.count === 1 ? 0 : 2;
  if (button !== touch.button) {  // a finger came or went: the old gesture ends, the new one begins here
    if (touch.button >= 0) mouse('mouseup', touch.button, touch.x, touch.y);
    if (button >= 0) {
      mouse('mousemove', button, now.x, now.y);
      mouse('mousedown', button, now.x, now.y);
    }
  } else if (button >= 0) {
    mouse('mousemove', button, now.x, now.y);
    if (button === 2 && touch.spread > 0 && now.spread > 0)
      wheel(Math.log(now.spread / touch.spread) / Math.log(kZoomPerNotch), now.x, now.y);
  }
  Object.assign(touch, {button, x: now.x, y: now.y, spread: now.spread});
}

function acceptTouch() {
  for (const type of ['touchstart', 'touchmove', 'touchend', 'touchcancel'])
    window.addEventListener(type, onTouch, {capture: true, passive: false});
  window.addEventListener('wheel', onWheel, {capture: true, passive: false});
}
