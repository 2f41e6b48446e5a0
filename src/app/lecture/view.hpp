#pragma once
// A view: a self-contained unit that reads the app state and draws — its panel
// section, and the 3D view as one or more tiles (small multiples side by side, each a full
// render::FrameDesc: body, ghosts, trails). Explore (the demo, explore.hpp) is the first view; the
// lecture views follow. Adding a view = its files in this folder + one line in registry.cpp (the
// build picks the folder's .cpp files up). The host (host.hpp) owns the views, the selector and
// lecture mode.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec4.hpp>
#include <nlohmann/json_fwd.hpp>

#include "app/app_state.hpp"
#include "render/frame.hpp"

struct ImDrawList;

namespace app::lecture {

// A point a tile's picture must show, and the pixels it needs to spare from the picture's edges;
// `letter`: an axis tip, with room for its letter where the renderer puts it (right of it and up).
struct FitPoint {
  glm::dvec3 p;
  double margin_px = 0;
  bool letter = false;
};

// A name written boxed beside a point of the picture (an arrow's tip: "v′"), in the step's large type,
// moved out along the line from the origin until it covers neither the airplane nor an axis letter.
struct TileTag {
  glm::dvec3 at;
  std::string text;
  glm::vec4 color{0.1f, 0.1f, 0.12f, 1.0f};
};

// One small multiple: its frame, where it sits in the 3D view, and its two caption lines.
struct Tile {
  render::FrameDesc frame;  // width × height = the tile's size in framebuffer pixels
  int x = 0, y = 0;         // top-left corner in the 3D view, framebuffer pixels, y down
  std::string label;        // "SLERP" — drawn boxed at the tile's top left, in `color`
  std::string note;         // a live figure under the label ("det = 0.41: squashed")
  glm::vec4 color{0.1f, 0.1f, 0.12f, 1.0f};
  // What the picture must show whole, with the room each point needs (an axis tip keeps room for
  // its letter): view_tiles fits the camera's distance to it in the picture left below the caption
  // strip, so the airplane is as large as the tile allows. A view adds its animation's extremes
  // (every t of a race), so playing does not zoom. Empty: the frame's own distance.
  std::vector<FitPoint> fit;
  // Non-zero: `fit` is the same points whenever this number is the same (a view that caches them
  // says so), so the fitted camera is reused without reading them; 0: they are compared.
  std::uint64_t fit_generation = 0;
  std::vector<TileTag> tags;  // drawn by the host over the picture (tile_tags.cpp)
};

// A key a view answers, and the hint bar's words for it. One table (View::bindings) both handles
// the key and writes the bar, so the bar cannot show a key that does nothing in that view.
struct KeyBinding {
  std::vector<int> keys;  // GLFW key codes (any of them)
  std::string hint;       // "Space: play / pause"
  std::function<void(AppState&, bool shift)> run;
};

class View {
 public:
  virtual ~View() = default;
  virtual const char* id() const = 0;     // "interpolation": --view, the state JSON, slides
  virtual const char* title() const = 0;  // "Interpolation race": the selector
  virtual void enter(AppState& /*st*/) {}  // selected (by the selector, a key or a slide)
  virtual void update(AppState& /*st*/) {}  // every frame, after the app's animation (st.dt)
  virtual void panel(AppState& st) = 0;     // its panel section (ImGui)
  // The keys the view answers (bindings: handled by key(), listed by the hint bar), and what the
  // mouse does in its 3D view (the hint bar; every view has the camera's right-drag and scroll).
  virtual std::vector<KeyBinding> bindings() { return {}; }
  virtual std::vector<std::string> mouse_hints() const { return {"right-drag: camera", "scroll: zoom"}; }
  // A key (GLFW key code) through bindings(); true: consumed, the app does not see it.
  bool key(AppState& st, int key, bool shift);
  // The 3D view, width × height framebuffer pixels. No GL here: pure description.
  virtual std::vector<Tile> tiles(const AppState& st, int width, int height) const = 0;
  virtual bool tiled() const { return true; }  // more than one tile (E enlarges one of them)
  // A figure of the view's own over the 3D view beside its tiles (`tiles` as view_tiles gives them;
  // ImGui's background list, window coordinates), each text recorded in the host's view_texts.
  virtual void draw_board(AppState& /*st*/, ImDrawList* /*dl*/, const std::vector<Tile>& /*tiles*/) const {}
  // What tests read from --print-state-on-quit (the view's live figures).
  virtual void state(nlohmann::json& out) const;
};

// registry.cpp: every view, in the selector's order.
std::vector<std::unique_ptr<View>> make_views();

// Helpers for views (tiles.cpp).
// The frame every tile starts from: the app's camera, background, mesh and UI scale, no grid,
// no world axes, no gimbal rings (small multiples stay readable), the body's own axes on.
render::FrameDesc tile_frame(const AppState& st, int width, int height);
// The frame's camera moved as near as lets every point project inside the frame with its margins
// to spare, what they reach centred in it by the lens shift (render::Camera::shift); then `zoom`
// (the lecturer's) times that distance, still centred. Exact under the perspective, not a bound.
render::Camera fit_camera(const render::FrameDesc& f, const std::vector<FitPoint>& points, double zoom = 1.0);
// What a frame shows, as fit points: its body (the airplane's outline points through the body
// matrix) with its axis tips and their letters, its ghosts, its trails and its rings.
void add_frame_fit(std::vector<FitPoint>& out, const render::FrameDesc& f);
// The body alone under the matrix b (and its axis tips when `axes`), at the frame's UI scale.
void add_body_fit(std::vector<FitPoint>& out, const glm::dmat3& b, bool axes, float ui_scale);
// Any pose of the body (a drag, a drift): the sphere its axis tips reach (kBodyAxisScale, with
// their letters), in 26 directions.
void add_any_pose_fit(std::vector<FitPoint>& out, double radius, float ui_scale);
// A Tile::fit_generation no other fit points have had (process-wide, so two views never share one).
std::uint64_t new_fit_generation();
// The lecturer's zoom (the scroll wheel) as a factor on a fitted distance.
double zoom_factor(const AppState& st);
// A rectangle in pixels, y down.
struct PxRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PxRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
// Where the renderer draws the frame's axis letters (render/renderer.cpp: beside each body axis tip
// at 1.45 × its column, world axes at 1.8), in the frame's pixels (y down), a little generous.
std::vector<PxRect> axis_label_rects(const render::FrameDesc& f);
// The rectangle the airplane covers in the frame (its bounding box's corners carried through the
// body matrix and projected), in the frame's pixels (y down): where a caption would hide the body.
PxRect body_rect(const render::FrameDesc& f);
// Splits width × height into n tiles (1, 2 side by side, 3–4 as 2 × 2), filling `tiles` positions.
void lay_out(std::vector<Tile>& tiles, int width, int height);

}  // namespace app::lecture
