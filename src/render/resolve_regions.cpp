#include "render/resolve_regions.hpp"

#include <cstddef>
#include <utility>

namespace render {
namespace {

bool same_still(const TileBackdrop& a, const TileBackdrop& b) {
  return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height && a.background == b.background &&
         a.camera == b.camera && a.grid == b.grid && a.ui_scale == b.ui_scale;
}

bool same_still(const CanvasState& a, const CanvasState& b) {
  const CanvasBackdrop &x = a.backdrop, &y = b.backdrop;
  if (x.width != y.width || x.height != y.height || x.samples != y.samples || x.background != y.background ||
      x.tiles.size() != y.tiles.size() || a.parts.size() != x.tiles.size() || b.parts.size() != y.tiles.size())
    return false;
  for (std::size_t i = 0; i < x.tiles.size(); ++i)
    if (!same_still(x.tiles[i], y.tiles[i])) return false;
  return true;
}

bool same_drawing(const ScreenPart& a, const ScreenPart& b) { return a.what == b.what && a.rect == b.rect; }

// One trail's segments in two frames: b's matched to a's from where a has b's first one on.
PixelRect changed_segments(const ScreenPart* a, std::size_t na, const ScreenPart* b, std::size_t nb) {
  std::size_t shift = 0;
  while (shift < na && !same_drawing(a[shift], b[0])) ++shift;
  if (shift == na) shift = 0;
  PixelRect r;
  for (std::size_t k = 0; k < shift; ++k) r = unite(r, a[k].rect);
  for (std::size_t k = 0; k < nb; ++k) {
    if (k + shift < na && same_drawing(a[k + shift], b[k])) continue;
    r = unite(r, b[k].rect);
    if (k + shift < na) r = unite(r, a[k + shift].rect);
  }
  for (std::size_t k = nb + shift; k < na; ++k) r = unite(r, a[k].rect);
  return r;
}

// Where the parts of one tile differ: both places of a changed part, the place of one only one has.
// Parts are matched by slot — but a trail's segments by a shift as well: a trail kept as its last
// N points (the integration race's) drops its first segment as it gains one, and every segment
// then has the next one's slot; matched in order, only the two ends changed.
PixelRect changed_parts(const std::vector<ScreenPart>& a, const std::vector<ScreenPart>& b) {
  PixelRect r;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && is_trail_segment(a[i].slot) && is_trail_segment(b[j].slot) &&
        trail_of(a[i].slot) == trail_of(b[j].slot)) {
      const std::size_t ai = i, bj = j;
      while (i < a.size() && is_trail_segment(a[i].slot) && trail_of(a[i].slot) == trail_of(a[ai].slot)) ++i;
      while (j < b.size() && is_trail_segment(b[j].slot) && trail_of(b[j].slot) == trail_of(b[bj].slot)) ++j;
      r = unite(r, changed_segments(&a[ai], i - ai, &b[bj], j - bj));
    } else if (j == b.size() || (i < a.size() && a[i].slot < b[j].slot)) {
      r = unite(r, a[i++].rect);
    } else if (i == a.size() || b[j].slot < a[i].slot) {
      r = unite(r, b[j++].rect);
    } else {
      if (!(a[i] == b[j])) r = unite(r, unite(a[i].rect, b[j].rect));
      ++i;
      ++j;
    }
  }
  return r;
}

}  // namespace

std::vector<PixelRect> changed_between(const CanvasState& a, const CanvasState& b) {
  if (!same_still(a, b)) return {PixelRect{0, 0, b.backdrop.width, b.backdrop.height}};
  std::vector<PixelRect> rects;
  for (std::size_t t = 0; t < b.parts.size(); ++t) {
    const TileBackdrop& tile = b.backdrop.tiles[t];
    const PixelRect in_tile{tile.x, tile.y, tile.x + tile.width, tile.y + tile.height};
    const PixelRect r = intersect(changed_parts(a.parts[t], b.parts[t]), in_tile);
    if (!r.empty()) rects.push_back(r);
  }
  return rects;
}

std::optional<std::vector<PixelRect>> ResolveRegions::drawing_rects(const CanvasState& next) const {
  if (!copy_valid_ || !same_still(copy_, next)) return std::nullopt;
  long long changed = 0;
  for (const PixelRect& r : changed_between(now_, next)) changed += r.area();
  if (2 * changed > static_cast<long long>(next.backdrop.width) * next.backdrop.height) return std::nullopt;
  return changed_between(copy_, next);
}

void ResolveRegions::drawn(CanvasState now) {
  before_ = std::move(now_);
  now_ = std::move(now);
  drawn_since_copy_ = true;
}

std::vector<PixelRect> ResolveRegions::stale() const {
  if (copy_valid_ && !drawn_since_copy_) return {};
  if (!copy_valid_) return {PixelRect{0, 0, now_.backdrop.width, now_.backdrop.height}};
  return changed_between(copy_, now_);
}

long long ResolveRegions::changed_area() const {
  long long area = 0;
  for (const PixelRect& r : changed_between(before_, now_)) area += r.area();
  return area;
}

void ResolveRegions::copied() {
  copy_ = now_;
  copy_valid_ = true;
  drawn_since_copy_ = false;
}

void ResolveRegions::lost() { copy_valid_ = false; }

}  // namespace render
