#include "render/resolve_regions.hpp"

#include <cstddef>
#include <limits>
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
void changed_segments(const ScreenPart* a, std::size_t na, const ScreenPart* b, std::size_t nb,
                      std::vector<PixelRect>& out) {
  std::size_t shift = 0;
  while (shift < na && !same_drawing(a[shift], b[0])) ++shift;
  if (shift == na) shift = 0;
  for (std::size_t k = 0; k < shift; ++k) out.push_back(a[k].rect);
  for (std::size_t k = 0; k < nb; ++k) {
    if (k + shift < na && same_drawing(a[k + shift], b[k])) continue;
    out.push_back(b[k].rect);
    if (k + shift < na) out.push_back(a[k + shift].rect);
  }
  for (std::size_t k = nb + shift; k < na; ++k) out.push_back(a[k].rect);
}

// Where the parts of one tile differ: both places of a changed part, the place of one only one has.
// Parts are matched by slot — but a trail's segments by a shift as well: a trail kept as its last
// N points (the integration race's) drops its first segment as it gains one, and every segment
// then has the next one's slot; matched in order, only the two ends changed.
std::vector<PixelRect> changed_parts(const std::vector<ScreenPart>& a, const std::vector<ScreenPart>& b) {
  std::vector<PixelRect> out;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && is_trail_segment(a[i].slot) && is_trail_segment(b[j].slot) &&
        trail_of(a[i].slot) == trail_of(b[j].slot)) {
      const std::size_t ai = i, bj = j;
      while (i < a.size() && is_trail_segment(a[i].slot) && trail_of(a[i].slot) == trail_of(a[ai].slot)) ++i;
      while (j < b.size() && is_trail_segment(b[j].slot) && trail_of(b[j].slot) == trail_of(b[bj].slot)) ++j;
      changed_segments(&a[ai], i - ai, &b[bj], j - bj, out);
    } else if (j == b.size() || (i < a.size() && a[i].slot < b[j].slot)) {
      out.push_back(a[i++].rect);
    } else if (i == a.size() || b[j].slot < a[i].slot) {
      out.push_back(b[j++].rect);
    } else {
      if (!(a[i] == b[j])) {
        out.push_back(a[i].rect);
        out.push_back(b[j].rect);
      }
      ++i;
      ++j;
    }
  }
  return out;
}

}  // namespace

std::vector<PixelRect> changed_between(const CanvasState& a, const CanvasState& b) {
  if (!same_still(a, b)) return {PixelRect{0, 0, b.backdrop.width, b.backdrop.height}};
  std::vector<PixelRect> rects;
  for (std::size_t t = 0; t < b.parts.size(); ++t) {
    const TileBackdrop& tile = b.backdrop.tiles[t];
    const PixelRect in_tile{tile.x, tile.y, tile.x + tile.width, tile.y + tile.height};
    std::vector<PixelRect> changed = changed_parts(a.parts[t], b.parts[t]);
    for (PixelRect& r : changed) r = intersect(r, in_tile);
    for (const PixelRect& r : cluster_rects(changed, kMaxRectsPerTile)) rects.push_back(r);
  }
  return rects;
}

std::vector<PixelRect> cluster_rects(const std::vector<PixelRect>& rects, std::size_t max_count) {
  max_count = std::max<std::size_t>(max_count, 1);
  // Uniting two costs the pixels the union adds; one rectangle more costs another pass over the
  // tile's geometry and a few blits — on llvmpipe about as much as this many pixels (slide 22).
  constexpr long long kRectCostPx = 48 * 48;
  std::vector<PixelRect> out;
  const auto merge = [&](std::size_t i, std::size_t j) {
    out[i] = unite(out[i], out[j]);
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(j));
  };
  // One at a time into the few kept so far (a whole trail that changed is hundreds of segments).
  for (const PixelRect& r : rects) {
    if (r.empty()) continue;
    out.push_back(r);
    for (bool merged = true; merged;) {
      merged = false;
      std::size_t bi = 0, bj = 0;
      long long best = std::numeric_limits<long long>::max();
      for (std::size_t i = 0; i < out.size() && !merged; ++i)
        for (std::size_t j = i + 1; j < out.size() && !merged; ++j) {
          const long long added = unite(out[i], out[j]).area() - out[i].area() - out[j].area();
          // Overlapping ones always (drawn twice, a blended pixel would blend twice), cheap ones too.
          if (!intersect(out[i], out[j]).empty() || added <= kRectCostPx) {
            merge(i, j);
            merged = true;
          } else if (added < best) {
            best = added;
            bi = i;
            bj = j;
          }
        }
      if (!merged && out.size() > max_count) {
        merge(bi, bj);
        merged = true;
      }
    }
  }
  return out;
}

std::optional<std::vector<PixelRect>> ResolveRegions::drawing_rects(const CanvasState& next) const {
  if (!copy_valid_ || !same_still(copy_, next)) return std::nullopt;
  long long changed = 0;
  for (const PixelRect& r : changed_between(now_, next)) changed += r.area();
  const double canvas = static_cast<double>(next.backdrop.width) * next.backdrop.height;
  if (static_cast<double>(changed) > kMostlyChanged * canvas) return std::nullopt;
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
