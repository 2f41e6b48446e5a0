// Which parts of a canvas the renderer must resolve again for its single-sampled copy to show it:
// only where something changed since the canvas the copy holds (renderer.hpp's resolve_into and
// end_frame). Why: on llvmpipe a multisample resolve is a shader fetching every sample of every
// pixel — ~3 ms of the interpolation race's 13 ms window frame, though only its bodies move.
//
// A canvas is its still state — what its backdrop depends on but the ghosts (size, samples,
// backgrounds, cameras, grids, UI scale: backdrop_cache.hpp's key) — and, per tile, its parts
// (screen_bounds.hpp: body, axes, trail segments, ghosts …, each with where it can reach). Drawing
// is deterministic, so while the still state is the same, a pixel can differ only where a part
// that changed (or appeared, or went) was or is. Another still state, or a copy never made or
// bypassed, is the whole canvas.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "render/backdrop_cache.hpp"
#include "render/screen_bounds.hpp"

namespace render {

struct CanvasState {
  CanvasBackdrop backdrop;                     // ghosts included (they are parts too)
  std::vector<std::vector<ScreenPart>> parts;  // per backdrop tile, in canvas pixels
};

// Over this share of the canvas changed (a drag, a changed view), it is drawn whole and resolved
// straight into its target. Below it, drawing, resolving and copying only the changed part is the
// cheaper (llvmpipe: at 50 % the integration race's busier steps were drawn whole, and the next
// frame too, as the copy is then gone — 7 % more work over its cycle than with 75 %).
inline constexpr double kMostlyChanged = 0.75;

// Use, per canvas: drawing_rects(next) (where to draw it) → drawn(next) → stale() (what to
// resolve into the copy) → copied() once resolved; or lost() whenever the copy's contents go
// (its storage recreated) or a resolve went elsewhere instead.
class ResolveRegions {
 public:
  // Before drawing `next`: the rectangles that will be resolved into the copy for it — the only
  // ones worth drawing — or none (draw it whole) when the copy cannot be kept up so: it holds
  // nothing, another still state, or most of it (kMostlyChanged) changed since the one drawn before (then
  // resolve_into resolves straight into its target).
  std::optional<std::vector<PixelRect>> drawing_rects(const CanvasState& next) const;
  void drawn(CanvasState now);  // a canvas was drawn
  // The rectangles of the current canvas to resolve into the copy (none if nothing was drawn since).
  std::vector<PixelRect> stale() const;
  long long changed_area() const;  // pixels that changed from the canvas drawn before this one
  void copied();                   // the copy now holds the current canvas
  void lost();                     // the copy holds something else (a resolve went elsewhere)

 private:
  CanvasState before_, now_, copy_;
  bool copy_valid_ = false, drawn_since_copy_ = false;
};

// The rectangles (a few per tile, none overlapping) where canvas `b` can differ from canvas `a`:
// each changed part's places, clustered (cluster_rects) within its tile.
std::vector<PixelRect> changed_between(const CanvasState& a, const CanvasState& b);

// At most this many per tile: a body turning and its trail's two ends are three places apart.
inline constexpr std::size_t kMaxRectsPerTile = 4;

// `rects` gathered into at most `max_count` that do not overlap and hold them all: overlapping
// ones united, and ones whose union adds no more pixels than another rectangle would cost.
std::vector<PixelRect> cluster_rects(const std::vector<PixelRect>& rects, std::size_t max_count);

}  // namespace render
