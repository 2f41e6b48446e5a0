// The side panel: one ImGui window docked to the right of the 3D view, read top to bottom like an
// explorable explainer — what is stored, its numbers, all four side by side, gimbal lock, the
// arcball, screenshots.
#include "app/panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/gl.hpp"

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "app/panels.hpp"
#include "app/ui_style.hpp"
#include "app/lecture/host.hpp"
#include "orient/convert.hpp"
#include "orient/euler_sequence.hpp"

namespace app {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// The twelve sequences in the order lecturers list them: Tait–Bryan, then proper Euler.
constexpr const char* kSequences[12] = {"ZYX", "XYZ", "YXZ", "ZXY", "XZY", "YZX",
                                        "ZXZ", "ZYZ", "XYX", "XZX", "YXY", "YZY"};

void numbers_row(ImFont* mono, const char* label, int count, const char* values, bool selected) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  if (selected) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(210, 224, 250, 255));
  ImGui::TextUnformatted(label);
  ui::text_colored(ui::kMuted, "%d number%s", count, count == 1 ? "" : "s");
  ImGui::TableNextColumn();
  ImGui::PushFont(mono);
  ImGui::TextUnformatted(values);
  ImGui::PopFont();
}

}  // namespace

void all_four(AppState& st) {
  if (!ImGui::CollapsingHeader("All four, live   (storage: 9 / 3 / 3+1 / 4)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const RepState& rep = st.model.rep();
  const orient::Quat<double> q = rep.rotation();
  // The selected representation shows its stored numbers; the others are conversions of them.
  const orient::Mat3<double> m = rep.rep() == Rep::Matrix ? rep.matrix() : orient::matrix_from_quat(q);
  const orient::Euler<double> e =
      rep.rep() == Rep::Euler ? rep.euler() : orient::euler_from_quat(q, rep.sequence()).euler;
  const orient::AxisAngle<double> a = rep.rep() == Rep::AxisAngle ? rep.axis_angle() : orient::axis_angle_from_quat(q);
  const orient::Quat<double> qs = rep.rep() == Rep::Quaternion ? rep.quat() : q;
  if (!ImGui::BeginTable("four", 2, ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit)) return;
  ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("numbers", ImGuiTableColumnFlags_WidthStretch);
  char buf[256];
  const auto m3 = [&](int c, int r) { return ui::shown(m[c][r], 3); };
  ui::format(buf, sizeof buf, "%+.3f %+.3f %+.3f\n%+.3f %+.3f %+.3f\n%+.3f %+.3f %+.3f", m3(0, 0), m3(1, 0), m3(2, 0),
             m3(0, 1), m3(1, 1), m3(2, 1), m3(0, 2), m3(1, 2), m3(2, 2));
  numbers_row(st.fonts.numbers, "matrix", 9, buf, rep.rep() == Rep::Matrix);
  ui::format(buf, sizeof buf, "%+.1f° %+.1f° %+.1f°", ui::shown(e.angles[0] * kRadToDeg, 1),
             ui::shown(e.angles[1] * kRadToDeg, 1), ui::shown(e.angles[2] * kRadToDeg, 1));
  const std::string euler_label = "Euler " + orient::to_string(e.seq);
  numbers_row(st.fonts.numbers, euler_label.c_str(), 3, buf, rep.rep() == Rep::Euler);
  ui::format(buf, sizeof buf, "r = %+.3f %+.3f %+.3f\nθ = %.1f°", ui::shown(a.axis.x, 3), ui::shown(a.axis.y, 3),
             ui::shown(a.axis.z, 3), ui::shown(a.angle * kRadToDeg, 1));
  numbers_row(st.fonts.numbers, "axis-angle", 4, buf, rep.rep() == Rep::AxisAngle);
  ui::format(buf, sizeof buf, "%+.4f %+.4f\n%+.4f %+.4f", ui::shown(qs.w, 4), ui::shown(qs.x, 4), ui::shown(qs.y, 4),
             ui::shown(qs.z, 4));
  numbers_row(st.fonts.numbers, "quaternion", 4, buf, rep.rep() == Rep::Quaternion);
  ImGui::EndTable();
  ui::explain("Euler's rotation theorem: three numbers are enough. The matrix stores nine, so six "
              "constraints (RᵀR = I) must hold; the quaternion four, with ‖q‖ = 1.");
}

void sequence_selector(AppState& st) {
  orient::EulerSequence seq = st.model.rep().sequence();
  std::string upper = orient::to_string(seq);
  for (char& c : upper) c = static_cast<char>(c >= 'a' ? c - 'a' + 'A' : c);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
  if (ImGui::BeginCombo("##sequence", upper.c_str())) {
    for (const char* s : kSequences) {
      if (ImGui::Selectable(s, upper == s)) {
        std::string name = s;
        if (!seq.intrinsic)
          for (char& c : name) c = static_cast<char>(c - 'A' + 'a');
        st.model.set_sequence(*orient::parse_euler_sequence(name));
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  int intrinsic = seq.intrinsic ? 1 : 0;
  bool changed = ImGui::RadioButton("intrinsic", &intrinsic, 1);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("extrinsic", &intrinsic, 0);
  if (changed && (intrinsic == 1) != seq.intrinsic) {
    seq.intrinsic = intrinsic == 1;
    st.model.set_sequence(seq);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("intrinsic: about the body's own (rotating) axes; extrinsic: about the fixed world axes");
}

void gimbal_section(AppState& st) {
  if (!ImGui::CollapsingHeader("Gimbal lock", st.model.rep().rep() == Rep::Euler ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  const GimbalStatus g = st.model.gimbal_status();
  const orient::EulerSequence& seq = st.model.rep().sequence();
  if (!g.euler) {
    ui::explain("Store the orientation as Euler angles (key 2) to see the gimbal and its lock.");
  } else {
    // Honest wording: "lock" only at the lock; within 1° (rings highlighted) "near gimbal lock".
    const ui::GimbalWording w = ui::gimbal_wording(g.distance_deg, kGimbalLockDisplayDeg, kGimbalNearDeg, kGimbalLockMessage);
    ui::text_colored(w.color, "%s", w.line.c_str());
    if (!w.detail.empty()) ui::explain(w.detail.c_str());
    bool rings = st.model.gimbal_rings();
    if (ImGui::Checkbox("gimbal rings", &rings)) st.model.show_gimbal_rings(rings);
  }
  // The condition number of E: 1 far from lock, ∞ at it. log10 so the climb stays readable.
  std::vector<float> values(st.model.condition_history().begin(), st.model.condition_history().end());
  if (values.size() == 1) values.push_back(values.front());  // (a line needs two: the first 1/30 s)
  char overlay[64];
  if (std::isfinite(g.condition)) ui::format(overlay, sizeof overlay, "cond E = %.3g", g.condition);
  else ui::format(overlay, sizeof overlay, "cond E = ∞ (singular)");
  ImGui::PushStyleColor(ImGuiCol_PlotLines, g.locked ? ui::kAlarm : ui::kAccent);
  ImGui::PlotLines("##cond", values.data(), static_cast<int>(values.size()), 0, overlay, 0.0f, 8.0f,
                   ImVec2(ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 4.0f));
  ImGui::PopStyleColor();
  ui::explain("cond E, the Euler-rate condition number, plotted as log₁₀ over the last 8 s: 1 far from the lock, ∞ at it");
  if (!st.model.rate_gain_history().empty()) {
    const std::vector<float> gains(st.model.rate_gain_history().begin(), st.model.rate_gain_history().end());
    const float peak = std::max(1.0f, *std::max_element(gains.begin(), gains.end()));
    char o2[64];
    ui::format(o2, sizeof o2, "angles' speed ÷ airplane's: peak %.0f×", peak);
    ImGui::PlotLines("##gain", gains.data(), static_cast<int>(gains.size()), 0, o2, 0.0f, peak * 1.1f,
                     ImVec2(ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 3.0f));
  }
  const bool running = st.model.gimbal_demo().running();
  if (ImGui::Button(running ? "demo running…" : "Show me gimbal lock  (G)", ImVec2(ImGui::GetContentRegionAvail().x, 0)))
    start_gimbal_demo(st);
  (void)seq;
}

void arcball_section(AppState& st) {
  if (!ImGui::CollapsingHeader("Arcball")) return;
  ui::explain("Dragging from v to w on the glass ball turns about r = v̂×ŵ. Shoemake turns by twice the arc "
              "angle: then a drag depends only on where it starts and ends, and dragging back undoes it.");
  ArcballPrefs prefs = st.model.arc_prefs();
  int arc = prefs.arc_angle == ArcAngle::Doubled ? 0 : 1;
  if (ImGui::RadioButton("2θ (Shoemake)", &arc, 0)) prefs.arc_angle = ArcAngle::Doubled;
  ImGui::SameLine();
  if (ImGui::RadioButton("θ = acos v̂·ŵ", &arc, 1)) prefs.arc_angle = ArcAngle::Single;
  ImGui::TextUnformatted("Shift-drag about the nearest");
  int set = static_cast<int>(prefs.constraint_set);
  ImGui::RadioButton("body", &set, 0);
  ImGui::SameLine();
  ImGui::RadioButton("world", &set, 1);
  ImGui::SameLine();
  ImGui::RadioButton("camera axis", &set, 2);
  prefs.constraint_set = static_cast<ConstraintSet>(set);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SliderFloat("lag (slerp)", &prefs.lag, 0.0f, 0.95f, "%.2f");
  ImGui::Checkbox("fling on release", &prefs.fling);
  if (!(prefs == st.model.arc_prefs())) st.model.set_arc_prefs(prefs);
}

void screenshot_section(AppState& st) {
  if (!ImGui::CollapsingHeader("Screenshot")) return;
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  if (ImGui::Button("with panel  (S)", ImVec2(w, 0))) {
    ++st.screenshots_with_ui;
  }
  ImGui::SameLine();
  if (ImGui::Button("3D view  (Shift+S)", ImVec2(w, 0))) {
    ++st.screenshots_view_only;
  }
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
  if (ImGui::InputText("folder", st.screenshots_dir_edit, sizeof st.screenshots_dir_edit))
    st.screenshots_dir = st.screenshots_dir_edit;
  ui::explain("Named by time, never overwritten; the scene state is inside the PNG: "
              "orientlab render --from-png SHOT.png --out AGAIN.png");
}

namespace {

// The panel window at x (window coordinates), `width` framebuffer pixels wide; the drawer draws its
// own (opaque) background, being over the 3D view.
void panel_window(AppState& st, float x, int width, ImGuiWindowFlags extra) {
  const bool drawer = st.layout.drawer;
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  ImGui::SetNextWindowPos(ImVec2(x, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(width) / ratio, static_cast<float>(st.layout.fb_height) / ratio));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | extra;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);  // square: it must cover its whole strip
  if (!drawer) ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));  // clear_panel_background paints it
  ImGui::Begin("orientlab", nullptr, flags);
  if (!drawer) ImGui::PopStyleColor();
  ImGui::PopStyleVar();
  if (drawer && ImGui::Button("Close the panel  (Tab)", ImVec2(ImGui::GetContentRegionAvail().x, 0)))
    st.drawer_open = false;
  lecture::draw_view_section(st);  // the view selector, slide list and the current view's section (lecture/host.hpp)
  screenshot_section(st);
  ImGui::End();
}

}  // namespace

void draw_panel(AppState& st) {
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  lecture::ViewHost::PanelView& pv = lecture::host(st).panel_view;
  const int shown = st.layout.drawer ? st.layout.drawer_width : st.layout.panel_width;
  if (shown > 0) {
    panel_window(st, static_cast<float>(st.layout.fb_width - shown) / ratio, shown, 0);
    if (pv.hidden) pv.scroll_when_shown = pv.scroll;
    pv.hidden = false;
    return;
  }
  pv.hidden = true;
  // Hidden (Tab) while a lecture step waits to scroll the panel to its section: lay the panel out
  // now, off screen (right of the window, no inputs, nothing visible), at the width it will have,
  // so the scroll is set before the panel is shown — the first frame it appears in is scrolled,
  // rather than showing the top and jumping a frame later.
  const lecture::ViewHost* h = lecture::host_if_any(st);
  if (h == nullptr || !st.model.lecture().on || !h->scroll_pending) return;
  const float scale = st.ui_scale * st.content_scale;
  const float fraction = st.layout.drawer ? kDrawerMaxFraction : kPanelMaxFraction;
  const int width = std::min(static_cast<int>(std::lround(kPanelWidthAtScale1 * scale)),
                             static_cast<int>(static_cast<float>(st.layout.fb_width) * fraction));
  if (width <= 0) return;
  panel_window(st, static_cast<float>(st.layout.fb_width) / ratio + 16.0f, width, ImGuiWindowFlags_NoInputs);
}

void set_clear_color_8bit(unsigned r, unsigned g, unsigned b) {
  // A quarter above each byte: llvmpipe rounds a clear's colour where it clears whole 64-pixel
  // tiles and truncates it elsewhere, so a colour like 0.975 (248.6) came out 249 or 248 depending
  // on which pixels a clear covered — and a window drawn in parts differed from one drawn whole.
  const auto channel = [](unsigned v) { return (static_cast<float>(v) + 0.25f) / 255.0f; };
  glClearColor(channel(r), channel(g), channel(b), 1.0f);
}

render::PixelRect panel_rect(const AppState& st) {
  return {st.layout.view_width, 0, st.layout.view_width + st.layout.panel_width, st.layout.fb_height};
}

void clear_panel_background(const AppState& st) {
  clear_panel_background(st, {render::PixelRect{0, 0, st.layout.fb_width, st.layout.fb_height}});
}

void clear_panel_background(const AppState& st, const std::vector<render::PixelRect>& only) {
  const render::PixelRect panel = panel_rect(st);
  if (panel.empty()) return;
  // The style's opaque WindowBg, as ImGui would have drawn it (alpha 1: the blend is exact).
  const ImU32 c = ImGui::ColorConvertFloat4ToU32(ImGui::GetStyle().Colors[ImGuiCol_WindowBg]);
  glEnable(GL_SCISSOR_TEST);
  set_clear_color_8bit(c & 0xff, (c >> 8) & 0xff, (c >> 16) & 0xff);
  for (const render::PixelRect& r : only)
    if (const render::PixelRect p = render::intersect(r, panel); !p.empty()) {
      glScissor(p.x0, p.y0, p.x1 - p.x0, p.y1 - p.y0);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  glDisable(GL_SCISSOR_TEST);
}

ViewOverlayClip::ViewOverlayClip(const AppState& st) {
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  ImGui::GetBackgroundDrawList()->PushClipRect(
      ImVec2(0, 0), ImVec2(static_cast<float>(st.layout.view_width) / ratio, static_cast<float>(st.layout.fb_height) / ratio),
      true);
}

ViewOverlayClip::~ViewOverlayClip() { ImGui::GetBackgroundDrawList()->PopClipRect(); }

void representation_panel(AppState& st) {
  rep_selector(st);
  rep_editor(st);
  ImGui::Spacing();
  // With Euler angles stored, gimbal lock is the point: show it before the comparison table.
  const bool euler = st.model.rep().rep() == Rep::Euler;
  if (euler) gimbal_section(st);
  all_four(st);
  if (!euler) gimbal_section(st);
  arcball_section(st);
}

}  // namespace app
