// The two presentation strategies (frame.hpp): whole frames, and frames drawn where they changed.
#include <imgui.h>

#include "app/canvas.hpp"
#include "app/frame.hpp"
#include "app/app.hpp"
#include "app/window_damage.hpp"
#include "render/renderer.hpp"

namespace app {
namespace {

class WholeFrame final : public Presentation {
 public:
  FramePlan plan(AppState& st, const render::Renderer& /*renderer*/) override {
    return {{render::PixelRect{0, 0, st.layout.fb_width, st.layout.fb_height}}, true};
  }
};

// Only where the frame changed (window_damage.hpp). Copying parts costs llvmpipe about four times a
// swap per pixel, so while frames change over more than half the window (a drag) they are drawn
// whole and swapped; after a swap the back buffer is undefined, so the next frame is drawn whole
// too, and shown in parts (a copy keeps the back buffer) if it changed less. A screenshot of the 3D
// view alone is read before the UI is drawn, so that frame is drawn whole.
class DamageTracked final : public Presentation {
 public:
  FramePlan plan(AppState& st, const render::Renderer& renderer) override {
    const int w = st.layout.fb_width, h = st.layout.fb_height;
    const std::vector<render::PixelRect> whole{render::PixelRect{0, 0, w, h}};
    const ImDrawData& ui = *ImGui::GetDrawData();
    std::vector<render::PixelRect> changed = changes(st, renderer, ui);
    long long area = 0;
    for (const render::PixelRect& r : changed) area += r.area();
    const bool unknown = st.window_exposed || st.screenshots_view_only > 0 || !drawable_in_parts(ui, w, h);
    // Two such frames running (a drag, not a race's busier step) before swapping: a swap costs the
    // next frame a whole drawing.
    const bool most = 2 * area > static_cast<long long>(w) * h, most_before = st.window_mostly_changed;
    st.window_mostly_changed = most;
    if (most && most_before) {
      st.window_exposed = true;  // (swapped: the back buffer is undefined)
      return {whole, true};
    }
    st.window_exposed = false;
    return {unknown ? whole : std::move(changed), false};
  }

 private:
  std::vector<render::PixelRect> changes(const AppState& st, const render::Renderer& renderer, const ImDrawData& ui) {
    damage_.begin(st.layout.fb_width, st.layout.fb_height);
    // What is under the UI, and where: moving the caption band or the panel changes the cells' hashes.
    const render::PixelRect canvas = canvas_rect(st), band = band_rect(st), panel = panel_rect(st);
    damage_.add_base(canvas, base_tag(1, canvas));
    damage_.add_base(band, base_tag(2, band));
    damage_.add_base(panel, base_tag(3, panel, ImGui::ColorConvertFloat4ToU32(ImGui::GetStyle().Colors[ImGuiCol_WindowBg])));
    for (const render::PixelRect& r : renderer.changes_to_present()) damage_.mark(r.moved(canvas.x0, canvas.y0));
    damage_.add_ui(ui);
    return damage_.finish();
  }

  WindowDamage damage_;
};

}  // namespace

std::unique_ptr<Presentation> whole_frame_presentation() { return std::make_unique<WholeFrame>(); }
std::unique_ptr<Presentation> damage_tracked_presentation() { return std::make_unique<DamageTracked>(); }

}  // namespace app
