// What of a frame can change from one frame to the next, part by part, and where on screen each
// part can reach: a rectangle of pixels around the body, each of its axes (with its letter), the
// world axes, the gimbal rings, each segment of each trail, each ghost.
//
// Why: the renderer resolves the multisampling of a canvas only where something changed since the
// frame before (resolve_regions.hpp) — on llvmpipe the resolve was the largest single cost of the
// interpolation race's window frame (~3 ms of 13), though only its four bodies move. A rectangle
// too small would leave stale pixels on screen, so every bound errs outwards: each part's convex
// hull in the world (the mesh's hull points carried through the body matrix, cubes around the arrows'
// ends) projected, widened by its widths in pixels, plus 2 pixels for multisampling and rounding;
// a point behind the eye gives the whole frame. tests/render/test_screen_bounds.cpp draws frames
// and checks that no drawn pixel lies outside.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/frame.hpp"
#include "render/mesh.hpp"

namespace render {

// [x0, x1) × [y0, y1) in a frame's (or canvas's) pixels, y up as GL's; empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
  PixelRect moved(int dx, int dy) const { return {x0 + dx, y0 + dy, x1 + dx, y1 + dy}; }
  bool operator==(const PixelRect&) const = default;
};

PixelRect unite(const PixelRect& a, const PixelRect& b);      // the smallest holding both (empty ones ignored)
PixelRect intersect(const PixelRect& a, const PixelRect& b);  // empty if they do not overlap

// One part of a frame. Its pixels depend only on `what`, on the frame's still state (size,
// background, camera, grid, UI scale: backdrop_cache.hpp's key without the ghosts) and on the
// parts overlapping it — so where no part changed, the frame's pixels did not either.
struct ScreenPart {
  std::uint64_t slot = 0;         // which part (its kind and indices): the same part in the next frame
  std::array<double, 14> what{};  // all it depends on beyond the still state (matrix, points, colour …)
  PixelRect rect;                 // where it can reach, in the frame's pixels
  bool operator==(const ScreenPart&) const = default;
};

// The frame's parts, sorted by slot. `mesh` is the frame's (FrameDesc::mesh, or the renderer's
// airplane when that is null).
std::vector<ScreenPart> screen_parts(const FrameDesc& f, const Mesh& mesh);

PixelRect bounds_of(const std::vector<ScreenPart>& parts);  // the rectangle holding them all

// Whether a slot is a trail's segment, and which trail (its index in FrameDesc::trails).
bool is_trail_segment(std::uint64_t slot);
std::uint64_t trail_of(std::uint64_t slot);

}  // namespace render
