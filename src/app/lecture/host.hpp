#pragma once
// The views' host: which view is shown, the selector, lecture mode, and the few hooks the app's
// frame calls (frame.cpp, panel.cpp, input.cpp, state_dump.cpp, canvas.cpp — one line each).
// The first view, "explore" (explore.hpp), is the demo's own panel and frame.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

struct ImDrawList;
struct ImFont;
struct ImVec2;

#include "app/app_state.hpp"
#include "app/lecture/lecture.hpp"
#include "app/lecture/view.hpp"
#include "render/screen_bounds.hpp"

namespace app::lecture {

struct ViewHost {
  std::vector<std::unique_ptr<View>> views = make_views();
  int active = 0;  // index into views; 0: explore
  // E: one tile of a tiled view enlarged to the whole 3D view (−1: all tiles); a view chosen goes back.
  int enlarged = -1;
  Lecture lecture;
  // The panel as last drawn (state(): tests check what a slide scrolled into view), window
  // coordinates: its scroll, visible height, and where the current slide's focus section starts
  // relative to the panel's top (−1: not drawn).
  struct PanelView {
    float scroll = 0, height = 0, focus_y = -1;
    bool hidden = false;            // Tab: not drawn last frame (panel.cpp)
    float scroll_when_shown = -1;   // the scroll of the first frame after the panel was hidden
    float slide_name_room = 0, slide_name_width = 0;  // the slide selector's preview: its room, the name's width
  } panel_view;
  // Each tile's label and note as one block in the caption strip above its picture (view_tiles,
  // draw_overlay), with what it must keep off. As last drawn, window coordinates (tests check them).
  struct TileCaption {
    std::vector<PxRect> boxes;   // the label's and the note's
    std::vector<PxRect> labels;  // the tile's axis letters
    PxRect body;                 // the airplane (body_rect)
    std::vector<PxRect> tags;    // its tags' boxes, over the picture (Tile::tags)
  };
  std::vector<TileCaption> tile_captions;
  // Every text drawn over the 3D view in the last frame — tile labels and notes, the caption band's
  // lines, the drawer's button — window coordinates, with its glyph size (em); `point`: it carries
  // the step's point (not a key hint). Tests check the sizes and that no two overlap.
  struct ViewText {
    std::string what;
    PxRect box;
    float size = 0;
    bool point = true;
  };
  std::vector<ViewText> view_texts;
  // view_tiles' fitted cameras, one per tile, with what each was fitted to (fit_camera bisects over
  // hundreds of points; view_tiles runs a few times a frame, the points change only with the figure).
  struct FitMemo {
    std::array<double, 11> key{};
    render::Camera camera;
  };
  mutable std::vector<FitMemo> fit_memo;
  View* current() const { return views[static_cast<std::size_t>(active)].get(); }
  int find(std::string_view id) const;  // -1 if none
};

// The host of st (created on first use).
ViewHost& host(AppState& st);
const ViewHost* host_if_any(const AppState& st);

// Selects a view by id ("" = explore); false if there is no such view.
bool select_view(AppState& st, std::string_view id);
// All view ids in the selector's order, "explore" first (for --view's help and errors).
std::vector<std::string> view_ids();

// The hooks.
bool handle_key(AppState& st, int key, bool shift);  // input.cpp: true = consumed
// The hint bar's items for the current view, from the same tables the keys are handled by: what
// the mouse does, the view's keys, the views' and the lecture's, and the app's (All); or, for
// lecture mode's caption band, the next slide's key, the view's, the lecture's other keys and Tab (Band).
enum class HintSet { All, Band };
std::vector<std::string> key_hints(const AppState& st, HintSet set = HintSet::All);
void update(AppState& st);                           // frame.cpp, after update_animation
void draw_view_section(AppState& st);  // panel.cpp: the selector and slide list, then the view's section
// Views call this where a section a slide's caption points at begins (Slide::focus): when that
// slide opens, the panel is scrolled once so the section starts near its top.
void panel_anchor(AppState& st, const char* id);
inline constexpr const char* kFocusRotateVector = "rotate-vector";  // quaternion.cpp: v' = q v q⁻¹, R v
inline constexpr const char* kFocusSpeedPlot = "speed-plot";        // interpolation.cpp: plot and max/min table
inline constexpr const char* kFocusChainPlot = "chain-plot";        // interpolation_chain.cpp: plot and ω jumps
// frame.cpp, before the app's draw_view_overlay: tile captions, the slide caption band.
void draw_overlay(AppState& st);
// tile_tags.cpp: a tile's tags over its picture (`origin`: the picture's top left, window
// coordinates), each clear of what `tc` holds, added to it and to the host's view_texts.
void draw_tile_tags(ViewHost& h, ImDrawList* dl, const Tile& t, ImVec2 origin, float ratio, ImFont* font, float size,
                    ViewHost::TileCaption& tc);
bool lecture_on(const AppState& st);  // overlay.cpp: lecture mode shows its own key help in the band
// The current view's tiles for the window's layout: the 3D view minus lecture mode's caption band
// (tiles_height: what a view's tiles() gets — views that map the mouse into a tile use it too).
std::vector<Tile> view_tiles(const AppState& st);
int tiles_height(const AppState& st);
// The smallest glyph size (em, window coordinates) of a text carrying a step's point in the 3D
// view: 1/32 of the window's height — 24 px on a 1024×768 projector, what a slide deck uses for
// its smallest text.
inline constexpr float kInViewTextFraction = 1.0f / 32.0f;
float in_view_text_px(const AppState& st);
// caption.cpp: the caption band's height in framebuffer pixels (0 when lecture mode is off), and
// drawing it (ImGui background list).
int caption_band_pixels(const AppState& st);
void draw_caption(AppState& st);
void state(const AppState& st, nlohmann::json& out);  // state_dump.cpp
// tile_ball.cpp: a drag pressed at `cursor` (window coordinates) takes the ball of the tile under
// it — centre and radius of that tile, its camera (st.ball_tile) — input.cpp; and the drags and the
// ball as last set, for the state JSON.
void aim_arcball(AppState& st, glm::dvec2 cursor);
void ball_state(const AppState& st, nlohmann::json& out);

}  // namespace app::lecture
