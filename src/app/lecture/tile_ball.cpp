// The arcball of a tiled view: each small multiple is a glass ball of its own. A drag takes the
// ball of the tile it starts in — centred on that tile, its radius the tile's (as Explore's is the
// whole view's) — and that tile's camera turns the ball's increments into the world, so a drag to
// the right turns the near side of that tile's airplane to the right, whichever tile it is.
#include <algorithm>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/lecture/host.hpp"

namespace app::lecture {

BallTile arcball_tile(AppState& st, glm::dvec2 cursor) {
  const double ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0;
  BallTile b;
  // The whole view by default (a view with no tiles yet): update_layout's circle, the app's camera.
  b.x1 = static_cast<float>(st.layout.view_width / ratio);
  b.y1 = static_cast<float>(tiles_height(st) / ratio);
  b.camera.yaw_deg = st.model.scene().camera.yaw;
  b.camera.pitch_deg = st.model.scene().camera.pitch;
  host(st);  // (the views exist from the first frame on: a press in it finds its tile too)
  const std::vector<Tile> tiles = view_tiles(st);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const Tile& t = tiles[i];
    const double x0 = t.x / ratio, y0 = t.y / ratio, x1 = (t.x + t.frame.width) / ratio,
                 y1 = (t.y + t.frame.height) / ratio;
    if (cursor.x < x0 || cursor.x >= x1 || cursor.y < y0 || cursor.y >= y1) continue;
    b.index = static_cast<int>(i);
    b.x0 = static_cast<float>(x0), b.y0 = static_cast<float>(y0), b.x1 = static_cast<float>(x1),
    b.y1 = static_cast<float>(y1);
    b.camera = t.frame.camera;
    break;
  }
  return b;
}

void ball_state(const AppState& st, nlohmann::json& out) {
  const auto q = [](const orient::Quat<double>& r) { return nlohmann::json{r.w, r.x, r.y, r.z}; };
  nlohmann::json drags = nlohmann::json::array();
  for (const DragRecord& d : st.model.drags()) {
    drags.push_back({{"tile", d.tile.index},
                     {"rect", {d.tile.x0, d.tile.y0, d.tile.x1, d.tile.y1}},
                     {"camera", {{"yaw", d.tile.camera.yaw_deg}, {"pitch", d.tile.camera.pitch_deg}}},
                     {"before", q(d.before)},
                     {"after", q(d.after)}});
  }
  out["drags"] = drags;
  out["arcball"] = {{"center", {st.model.arcball().center().x, st.model.arcball().center().y}}, {"radius", st.model.arcball().radius()}};
}

}  // namespace app::lecture
