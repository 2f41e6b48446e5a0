// Euler angles step by step: four tiles — the intrinsic ZYX sequence and the extrinsic XYZ one
// (the same matrix R = R_Z R_Y R_X, read about moving or fixed axes) animated rotation by rotation,
// and the same three angles composed as ZYX and as XYZ (slide "Euler Angles": no standard order).
#include "app/lecture/euler_steps.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/lecture/explore.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kStepSeconds = 1.2, kRestSeconds = 1.5;
// The axes' colours (x red, y green, z blue, as everywhere), and the tiles'.
constexpr glm::vec4 kAxisColor[3] = {{0.85f, 0.20f, 0.20f, 1.0f}, {0.15f, 0.60f, 0.20f, 1.0f}, {0.15f, 0.35f, 0.90f, 1.0f}};
constexpr glm::vec4 kIntrinsic{0.85f, 0.33f, 0.10f, 1.0f}, kExtrinsic{0.55f, 0.20f, 0.70f, 1.0f},
    kOrderA{0.10f, 0.35f, 0.85f, 1.0f}, kOrderB{0.15f, 0.55f, 0.20f, 1.0f};
constexpr glm::vec3 kStartGhost{0.55f, 0.55f, 0.60f};
constexpr double kPitchDeg = 45.0;

orient::Quat<double> about(int axis, double deg) {
  glm::dvec3 a(0.0);
  a[axis] = 1.0;
  return orient::quat_from_axis_angle(orient::AxisAngle<double>{a, deg * kDeg});
}

double share(double s, int step) { return std::clamp(s - step, 0.0, 1.0); }  // how far step 0, 1, 2 has got
glm::dmat3 matrix(const orient::Quat<double>& q) { return glm::dmat3(orient::matrix_from_quat(q)); }

// One of the two animated sequences: its rotations' axes in order (2 = z, 1 = y, 0 = x) and where
// the body is after s of them.
struct Sequence {
  std::array<int, 3> axes;
  bool moving_axes;  // intrinsic: each rotation about the body's axis as it is then
};
constexpr Sequence kIntrinsicZYX{{2, 1, 0}, true}, kExtrinsicXYZ{{0, 1, 2}, false};

}  // namespace

orient::Quat<double> EulerStepsView::intrinsic(double at) const {
  // R_Z(a)·R_Y(b)·R_X(c), each factor grown in turn: right-multiplying turns about the body's axes.
  return orient::hamilton(orient::hamilton(about(2, deg[0] * share(at, 0)), about(1, deg[1] * share(at, 1))),
                          about(0, deg[2] * share(at, 2)));
}

orient::Quat<double> EulerStepsView::extrinsic(double at) const {
  // R_X(c) first, then R_Y(b), then R_Z(a), each left-multiplied: about the fixed world axes.
  return orient::hamilton(orient::hamilton(about(2, deg[0] * share(at, 2)), about(1, deg[1] * share(at, 1))),
                          about(0, deg[2] * share(at, 0)));
}

orient::Quat<double> EulerStepsView::zyx() const { return intrinsic(3.0); }

orient::Quat<double> EulerStepsView::xyz() const {
  return orient::hamilton(orient::hamilton(about(0, deg[2]), about(1, deg[1])), about(2, deg[0]));
}

bool EulerStepsView::set_up(AppState& st, const ViewSetup& setup) {
  const auto* e = std::get_if<EulerStepsSetup>(&setup);
  if (!e) return View::set_up(st, setup);
  deg = e->deg;
  s = e->s;
  playing = e->playing;
  return true;
}

void EulerStepsView::update(AppState& st) {
  if (!playing) return;
  s += st.dt / kStepSeconds;
  if (s > 3.0 + kRestSeconds / kStepSeconds) s = 0.0;
}

std::vector<KeyBinding> EulerStepsView::bindings() {
  const auto step = [this](int by) {
    return [this, by](AppState&, bool) {
      playing = false;
      s = std::clamp(by > 0 ? std::floor(s) + 1.0 : std::ceil(s) - 1.0, 0.0, 3.0);
    };
  };
  return {{{GLFW_KEY_SPACE}, playing ? "Space: pause" : "Space: play", [this](AppState&, bool) { playing = !playing; }},
          {{GLFW_KEY_RIGHT}, "", step(1)},
          {{GLFW_KEY_LEFT}, "← →: one rotation", step(-1)},
          {{GLFW_KEY_HOME}, "Home: from the start", [this](AppState&, bool) { s = 0.0; }}};
}

void EulerStepsView::panel(AppState& /*st*/) {
  ui::heading("Euler angles, one rotation after another");
  ui::explain("R = Rz(a₁)·Ry(a₂)·Rx(a₃). Top left: intrinsic — about the body's z, then its new y, then "
              "its new x. Top right: extrinsic — about the world's X, then Y, then Z (the reverse order). Both "
              "arrive at R. Bottom: the same three angles as ZYX and as XYZ — no standard order.");
  const char* names[3] = {"a₁ about z", "a₂ about y", "a₃ about x"};
  for (int k = 0; k < 3; ++k) {
    ImGui::PushID(k);
    static const double kMin = -180, kMax = 180;
    double shown = ui::shown(deg[static_cast<std::size_t>(k)], "%.0f°");
    if (ImGui::SliderScalar(names[k], ImGuiDataType_Double, &shown, &kMin, &kMax, "%.0f°")) deg[static_cast<std::size_t>(k)] = shown;
    ImGui::PopID();
  }
  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)")) playing = !playing;
  ImGui::SameLine();
  if (ImGui::Button("from the start  (Home)")) s = 0.0;
}

namespace {

constexpr float kTurningAxisWidth = 6.0f;

// Step k's axis (0–2): intrinsic, the body's axis as it is at the step's start; extrinsic, the world's.
glm::dvec3 turning_axis(const EulerStepsView& v, const Sequence& seq, int k) {
  glm::dvec3 e(0.0);
  e[seq.axes[static_cast<std::size_t>(k)]] = 1.0;
  return seq.moving_axes ? matrix(v.intrinsic(static_cast<double>(k))) * e : e;
}

// The nose tip's path over the steps done so far, each step in its axis's colour, and the current
// step's axis through the body: where the sequence has been and what it turns about now.
void draw_steps(render::FrameDesc& f, const EulerStepsView& v, const Sequence& seq, double s) {
  const auto at = [&](double t) { return seq.moving_axes ? v.intrinsic(t) : v.extrinsic(t); };
  const glm::dvec3 nose{1.12, 0.0, 0.0};
  for (int k = 0; k < 3 && s > k; ++k) {
    std::vector<glm::dvec3> path;
    const double end = std::min(s, k + 1.0);
    for (int i = 0; i <= 32; ++i) path.push_back(matrix(at(k + (end - k) * i / 32.0)) * nose);
    f.trails.push_back({kAxisColor[seq.axes[static_cast<std::size_t>(k)]], path, 4.0f});
    if (s >= k + 1.0) f.ghosts.push_back({matrix(at(k + 1.0)), glm::vec3(kAxisColor[seq.axes[static_cast<std::size_t>(k)]]), 0.18f});
  }
  if (s >= 3.0) return;  // (at rest: no axis turning)
  const int now = std::min(static_cast<int>(std::floor(s)), 2);
  const glm::dvec3 a = turning_axis(v, seq, now) * double{render::sizes::kBodyAxisScale};
  f.trails.push_back({kAxisColor[seq.axes[static_cast<std::size_t>(now)]], {-a, a}, kTurningAxisWidth});
}

// What a top tile keeps in sight through its whole sequence (one camera, no zoom while it plays):
// every half step's pose with its axis tips and letters, both ends of each step's turning axis,
// and the world axes with their letters where the tile draws them.
std::vector<FitPoint> sequence_fit(const EulerStepsView& v, const Sequence& seq, const render::FrameDesc& f) {
  using namespace render::sizes;
  std::vector<FitPoint> fit;
  for (int k = 0; k <= 6; ++k)
    add_body_fit(fit, matrix(seq.moving_axes ? v.intrinsic(k * 0.5) : v.extrinsic(k * 0.5)), true, f.ui_scale);
  const double margin = (0.5 * kTurningAxisWidth + 4.0) * drawn_scale(f.ui_scale);
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 a = turning_axis(v, seq, k) * double{kBodyAxisScale};
    fit.push_back({-a, margin});
    fit.push_back({a, margin});
  }
  if (f.world_axes)
    for (int k = 0; k < 3; ++k) fit.push_back({glm::dvec3(k == 0, k == 1, k == 2) * double{kWorldAxisLength}, margin, true});
  return fit;
}

// "−35°": an angle with the typographic minus (the hyphen reads as a dash from the back row).
std::string angle(double deg) {
  char buf[32];
  ui::format(buf, sizeof buf, "%s%.0f°", deg < -0.5 ? "−" : "", std::abs(deg));
  return buf;
}

// One line (a short caption strip leaves the airplane room): the three rotations in the tile's
// order, and which is turning now.
std::string sequence_note(const EulerStepsView& v, bool intrinsic, double s) {
  const auto& d = v.deg;
  const std::string nbsp = "\u00a0";
  std::string out = intrinsic ? "z" + nbsp + angle(d[0]) + nbsp + "→ y'" + nbsp + angle(d[1]) + nbsp + "→ x''" + nbsp + angle(d[2])
                              : "X" + nbsp + angle(d[2]) + nbsp + "→ Y" + nbsp + angle(d[1]) + nbsp + "→ Z" + nbsp + angle(d[0]);
  char buf[48];
  if (s >= 3.0) ui::format(buf, sizeof buf, ": done");
  else ui::format(buf, sizeof buf, ": %d of 3", static_cast<int>(std::floor(s)) + 1);
  return out + buf;
}

}  // namespace

std::vector<Tile> EulerStepsView::tiles(const AppState& st, int width, int height) const {
  std::vector<Tile> out(4);
  for (Tile& t : out) {
    t.frame = tile_frame(st, width, height);
    t.frame.ghosts.push_back({glm::dmat3(1.0), kStartGhost, 0.20f});  // the start, in every tile
  }
  // 1, 2: the sequence about the moving body axes beside the one about the fixed world axes.
  out[0].frame.body = matrix(intrinsic(s));
  draw_steps(out[0].frame, *this, kIntrinsicZYX, s);
  out[0].label = "intrinsic: about the body's axes";
  out[0].color = kIntrinsic;
  out[0].note = sequence_note(*this, true, s);
  out[1].frame.body = matrix(extrinsic(s));
  out[1].frame.world_axes = true;  // (the axes it turns about)
  draw_steps(out[1].frame, *this, kExtrinsicXYZ, s);
  out[1].label = "extrinsic: about the world's axes";
  out[1].color = kExtrinsic;
  out[1].note = sequence_note(*this, false, s);
  // 3, 4: the same angles in another order end elsewhere.
  const double apart = orient::angle_between(zyx(), xyz()) / kDeg;
  char buf[160];
  out[2].frame.body = matrix(zyx());
  out[2].label = "ZYX: Rz·Ry·Rx";
  out[2].color = kOrderA;
  out[2].note = "z " + angle(deg[0]) + ", y " + angle(deg[1]) + ", x " + angle(deg[2]);
  out[3].frame.body = matrix(xyz());
  out[3].frame.ghosts.push_back({matrix(zyx()), glm::vec3(kOrderA), 0.25f});  // where ZYX ended
  out[3].label = "XYZ: Rx·Ry·Rz";
  out[3].color = kOrderB;
  ui::format(buf, sizeof buf, "the same angles: %.0f° from ZYX (blue ghost)", apart);
  out[3].note = buf;
  lay_out(out, width, height);
  // Cameras from a little higher than the app's (the airplane seen more from above shows more of
  // its wings), fitted by the host (Tile::fit) to what each tile shows through the whole animation.
  for (Tile& t : out) t.frame.camera.pitch_deg = kPitchDeg;
  out[0].fit = sequence_fit(*this, kIntrinsicZYX, out[0].frame);
  out[1].fit = sequence_fit(*this, kExtrinsicXYZ, out[1].frame);
  std::vector<FitPoint> orders;  // (both bottom tiles: one scale side by side)
  for (const glm::dmat3& m : {glm::dmat3(1.0), matrix(zyx()), matrix(xyz())}) add_body_fit(orders, m, true, out[2].frame.ui_scale);
  out[2].fit = out[3].fit = orders;
  return out;
}

void EulerStepsView::state(nlohmann::json& out) const {
  out["s"] = s;
  out["playing"] = playing;
  out["intrinsic_vs_extrinsic_deg"] = orient::angle_between(intrinsic(s), extrinsic(s)) / kDeg;
  out["zyx_vs_xyz_deg"] = orient::angle_between(zyx(), xyz()) / kDeg;
}

}  // namespace app::lecture
