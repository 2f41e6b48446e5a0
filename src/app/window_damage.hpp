#pragma once
// Where the window's next frame can differ from the one it shows, so that a software-rendered
// window draws and presents only there (window_main.cpp; platform/glfw_window.hpp's present_parts).
// Why: on llvmpipe the UI's fragments are about a third of the interpolation race's window frame
// (~4.5 ms at 1280×720), though most of the panel is the same frame after frame; clipping the UI to
// a fifth of its height took 3.5 ms off the frame, and the copy of the 3D view into the window
// (~1.5 ms) shrinks the same way.
//
// The window is a grid of kCell-pixel cells. Each frame, every cell gets a hash of everything
// drawn over it, in order: the base under the UI (which of the 3D view, the caption band or the
// panel's background), each UI triangle reaching it (its vertices, clip rectangle and texture), and
// a mark where the 3D view's pixels changed. Drawing is deterministic, so a cell whose hash is the
// previous frame's shows the same pixels: only the others are drawn again.
#include <cstdint>
#include <vector>

#include <imgui.h>

#include "render/screen_bounds.hpp"

namespace app {

class WindowDamage {
 public:
  static constexpr int kCell = 32;
  static constexpr std::size_t kMaxRects = 12;  // more are merged: each costs the UI's draw calls again

  // A new frame of width × height framebuffer pixels (rectangles here: GL's, y up from the bottom).
  void begin(int width, int height);
  // A region whose base (what is under the UI) looks like `tag` says.
  void add_base(const render::PixelRect& r, std::uint64_t tag);
  // Pixels that changed whatever the hashes say (the 3D view's resolved rectangles).
  void mark(const render::PixelRect& r);
  // ImGui's triangles, in display coordinates equal to framebuffer pixels (the caller checks the
  // framebuffer scale is 1), clipped as ImGui's OpenGL 3 backend clips them (clip_as_drawn).
  void add_ui(const ImDrawData& data);
  // Closes the frame: the rectangles to draw again, at most kMaxRects, not overlapping — the whole
  // window in the first frame or at a new size, none if nothing changed. (A window whose pixels are
  // lost, e.g. exposed, is drawn whole by the caller, which still needs what changed.)
  std::vector<render::PixelRect> finish();

 private:
  void mix_into(int col0, int row0, int col1, int row1, std::uint64_t value);

  int width_ = 0, height_ = 0, cols_ = 0, rows_ = 0;
  std::vector<std::uint64_t> now_, before_;
  std::vector<unsigned char> marked_;
  bool all_ = true;
};

// Whether ImGui's draw data can be drawn in parts of a width × height framebuffer: framebuffer
// scale 1 at the origin, the display that size (GLFW reads sizes apart: in a resize they can differ
// for a frame), no callbacks.
bool drawable_in_parts(const ImDrawData& data, int width, int height);
// A tag for add_base: the kind of base, where it is and its colour (a region that moves or is
// painted otherwise changes its cells).
std::uint64_t base_tag(int kind, const render::PixelRect& where, std::uint32_t colour = 0);

// The scissor ImGui's OpenGL 3 backend (1.86) sets for a clip rectangle, in GL pixels of a
// framebuffer `fb_height` tall, with framebuffer scale 1: it truncates, so fractional clip
// rectangles lose a pixel. Damage and redraw use exactly this rectangle.
render::PixelRect clip_as_drawn(float x0, float y0, float x1, float y1, int fb_height);

// Merges rectangles (not overlapping each other) pairwise, the pair adding the least area first,
// until at most `max` are left; merged ones absorb any they come to overlap.
std::vector<render::PixelRect> merge_rects(std::vector<render::PixelRect> rects, std::size_t max);

// While alive, `data` draws only inside `parts` (GL pixels, not overlapping): each command once per
// part its scissor reaches, clipped to it as clip_as_drawn says the backend clips and with only
// its triangles that reach the part, so a pixel of a part gets exactly what a whole frame gives
// it, and none outside gets anything. The commands and indices come back on destruction.
class DrawDataClip {
 public:
  DrawDataClip(ImDrawData& data, const std::vector<render::PixelRect>& parts, int fb_height);
  ~DrawDataClip();
  DrawDataClip(const DrawDataClip&) = delete;
  DrawDataClip& operator=(const DrawDataClip&) = delete;

 private:
  ImDrawData& data_;
  struct Kept {
    ImVector<ImDrawCmd> commands;
    ImVector<ImDrawIdx> indices;
  };
  std::vector<Kept> kept_;  // each list's own
};

}  // namespace app
