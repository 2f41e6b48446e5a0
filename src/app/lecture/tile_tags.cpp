// A tile's tags (Tile::tags): a name boxed beside a point of its picture — "v′" at the tip of its
// arrow — in the step's large type, where it covers neither the airplane, an axis letter, the
// tile's caption nor another tag: started just past the point, away from the origin's place on
// screen (an arrow from the origin then keeps its name beyond its head), and moved further out
// along that line until it is clear.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "app/lecture/host.hpp"
#include "app/lecture/rotation_between.hpp"

namespace app::lecture {
namespace {

bool clear_of(const PxRect& r, const ViewHost::TileCaption& tc) {
  if (r.overlaps(tc.body)) return false;
  for (const PxRect& l : tc.labels)
    if (r.overlaps(l)) return false;
  for (const PxRect& b : tc.boxes)
    if (r.overlaps(b)) return false;
  for (const PxRect& b : tc.tags)
    if (r.overlaps(b)) return false;
  return true;
}

// Where the tag's box goes: `tip` and `dir` (unit, window coordinates), the box's size, inside `pic`.
PxRect place(glm::dvec2 tip, glm::dvec2 dir, ImVec2 box, const PxRect& pic, const ViewHost::TileCaption& tc, float step) {
  const auto at = [&](double out) {
    const glm::dvec2 c = tip + dir * out;
    const float x0 = std::clamp(static_cast<float>(c.x) - box.x * 0.5f, pic.x0, std::max(pic.x1 - box.x, pic.x0));
    const float y0 = std::clamp(static_cast<float>(c.y) - box.y * 0.5f, pic.y0, std::max(pic.y1 - box.y, pic.y0));
    return PxRect{x0, y0, x0 + box.x, y0 + box.y};
  };
  // (half the box's diagonal in the direction: its nearest edge just clears the point)
  const double first = 0.5 * (std::abs(dir.x) * box.x + std::abs(dir.y) * box.y) + step * 0.25;
  for (int k = 0; k < 24; ++k)
    if (const PxRect r = at(first + k * step * 0.5); clear_of(r, tc)) return r;
  return at(first);  // (nowhere clear: where it belongs; the view-text tests say so)
}

}  // namespace

void draw_tile_tags(ViewHost& h, ImDrawList* dl, const Tile& t, ImVec2 origin, float ratio, ImFont* font, float size,
                    ViewHost::TileCaption& tc) {
  ViewProjection vp;
  vp.camera = t.frame.camera;
  vp.width = t.frame.width;
  vp.height = t.frame.height;
  const PxRect pic{origin.x, origin.y, origin.x + static_cast<float>(t.frame.width) / ratio,
                   origin.y + static_cast<float>(t.frame.height) / ratio};
  const auto window = [&](const glm::dvec3& p) {
    return glm::dvec2(origin.x, origin.y) + vp.project(p) / static_cast<double>(ratio);
  };
  const glm::dvec2 centre = window(glm::dvec3(0.0));
  const float pad = size * 0.25f;
  for (const TileTag& tag : t.tags) {
    const glm::dvec2 tip = window(tag.at);
    const glm::dvec2 d = tip - centre;
    const glm::dvec2 dir = glm::length(d) > 1e-6 ? d / glm::length(d) : glm::dvec2(1.0, 0.0);
    const ImVec2 ts = font->CalcTextSizeA(size, 1e9f, 0.0f, tag.text.c_str());
    const PxRect r = place(tip, dir, ImVec2(ts.x + 2 * pad, ts.y + 2 * pad), pic, tc, size);
    const ImU32 ink = ImGui::ColorConvertFloat4ToU32(ImVec4(tag.color.r, tag.color.g, tag.color.b, 1.0f));
    dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), IM_COL32(255, 255, 255, 230), pad);
    dl->AddRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), ink, pad, 0, std::max(1.5f, size * 0.08f));
    dl->AddText(font, size, ImVec2(r.x0 + pad, r.y0 + pad), ink, tag.text.c_str());
    tc.tags.push_back(r);
    h.view_texts.push_back({tag.text, r, size, true});
  }
}

}  // namespace app::lecture
