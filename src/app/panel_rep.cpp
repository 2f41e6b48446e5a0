// "Stored as": the selected representation — what it is, its formula, its numbers (editable),
// and its arithmetic's drift (slides "Rotation Matrices", "Euler Angles", "Axis-Angle
// Representation", "Quaternions" … "Quaternion Composition").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "app/panels.hpp"
#include "orient/convert.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace app {
namespace {

// What a matrix that is not a rotation does to the airplane, measured on its columns u, v, w (the
// body axes' images, slide "Rotation Matrices"): their lengths (≠ 1: stretched or squashed along
// that axis), the angles between them (≠ 90°: sheared) and det R (< 0: mirrored).
std::string matrix_distortion(const orient::Mat3<double>& m) {
  static const char* const kAxis[] = {"u (nose)", "v (wing)", "w (fin)"};
  const auto dot = [&](int a, int b) { return m[a][0] * m[b][0] + m[a][1] * m[b][1] + m[a][2] * m[b][2]; };
  std::string out;
  char buf[96];
  for (int c = 0; c < 3; ++c)
    if (const double len = std::sqrt(dot(c, c)); std::abs(len - 1.0) > 1e-4) {
      std::snprintf(buf, sizeof buf, "%s%s %s ×%.3g", out.empty() ? "" : ", ", kAxis[c],
                    len > 1.0 ? "stretched" : "squashed", len);
      out += buf;
    }
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const double cosang = dot(a, b) / std::sqrt(std::max(dot(a, a) * dot(b, b), 1e-300));
    if (const double deg = std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
        std::abs(deg - 90.0) > 0.01) {
      std::snprintf(buf, sizeof buf, "%ssheared: %c and %c at %.2f°", out.empty() ? "" : ", ", "uvw"[std::min(a, b)],
                    "uvw"[std::max(a, b)], deg);
      out += buf;
    }
  }
  if (orient::determinant(m) < 0.0) out += out.empty() ? "mirrored (det R < 0)" : ", mirrored (det R < 0)";
  return out;
}

void edit_matrix(AppState& st) {
  const RepState& rep = st.model.rep();
  ui::explain("Nine numbers: the columns u, v, w are where the body's x (nose), y (left wing) and z (fin) "
              "axes point. Each drag step multiplies: rounding slowly breaks RᵀR = I.");
  ui::formula(st.fonts.numbers, "R = [u v w]     R ← ΔR·R");
  ImGui::PushFont(st.fonts.numbers);
  orient::Mat3<double> m = rep.matrix();
  bool edited = false;
  const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      ImGui::PushID(r * 3 + c);
      ImGui::SetNextItemWidth(w);
      ImGui::PushStyleColor(ImGuiCol_Text, ui::kAxis[c]);
      edited |= ui::drag_double("##m", m[c][r], 0.002f, -2.0, 2.0, "%+.5f");
      ImGui::PopStyleColor();
      ImGui::PopID();
      if (c < 2) ImGui::SameLine();
    }
  }
  ImGui::PopFont();
  if (edited) st.model.edit_matrix(m);
  const double err = rep.orthonormality_error();
  ui::text("‖RᵀR − I‖ = %.2e    det R = %.6f", err, ui::shown(orient::determinant(m), 6));
  if (err > 1e-6) {
    const std::string what = matrix_distortion(m);
    ui::text_colored(ui::kAlarm, "not a rotation any more: %s", what.empty() ? "RᵀR ≠ I" : what.c_str());
  }
  bool ortho = rep.reorthonormalize;
  if (ImGui::Checkbox("re-orthonormalize after every step", &ortho)) st.model.set_reorthonormalize(ortho);
  ImGui::SameLine();
  if (ImGui::SmallButton("now##ortho")) {
    try {
      st.model.orthonormalize_now();
    } catch (const orient::InvalidRotation& e) {
      show_toast(st, e.what());
    }
  }
}

void edit_quaternion(AppState& st) {
  const RepState& rep = st.model.rep();
  ui::explain("Four numbers q = (w, x, y, z) = (cos θ/2, sin θ/2·r). Each drag step is one Hamilton "
              "product: 16 multiplications, 12 additions.");
  ui::formula(st.fonts.numbers, "q ← Δq·q");
  ImGui::PushFont(st.fonts.numbers);
  orient::Quat<double> q = rep.quat();
  double* parts[4] = {&q.w, &q.x, &q.y, &q.z};
  const char* names[4] = {"w", "x", "y", "z"};
  bool edited = false;
  for (int i = 0; i < 4; ++i) {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.75f);
    edited |= ui::drag_double(names[i], *parts[i], 0.003f, -2.0, 2.0, "%+.6f");
  }
  ImGui::PopFont();
  if (edited) st.model.edit_quat(q);
  const double n = rep.quat_norm();
  ui::text("‖q‖ = %.15f", n);
  if (std::abs(n - 1.0) > 1e-3) {  // (wrapped: at 200 % in a 1024 px drawer it is wider than the panel)
    ImGui::PushStyleColor(ImGuiCol_Text, ui::kAlarm);
    ImGui::TextWrapped("not a unit quaternion: the formula distorts the airplane");
    ImGui::PopStyleColor();
  }
  if (q.w < 0.0) ui::text_colored(ui::kMuted, "w < 0: −q is the same rotation (slide \"Quaternion Negation\")");
  bool normalize = rep.normalize_quat;
  if (ImGui::Checkbox("normalize after every step", &normalize)) st.model.set_normalize_quat(normalize);
  ImGui::SameLine();
  if (ImGui::SmallButton("now##norm")) st.model.normalize_now();
}

void edit_axis_angle(AppState& st) {
  const RepState& rep = st.model.rep();
  ui::explain("Three numbers for the unit axis r (two degrees of freedom) plus the angle θ. There is no "
              "product of axis-angles: each drag step converts to a quaternion, multiplies, converts back.");
  ui::formula(st.fonts.numbers, "(r, θ) → q → Δq·q → (r, θ)");
  orient::AxisAngle<double> a = rep.axis_angle();
  ImGui::PushFont(st.fonts.numbers);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.75f);
  const double lo = -1.0, hi = 1.0;
  glm::dvec3 r(ui::shown(a.axis.x, "%+.4f"), ui::shown(a.axis.y, "%+.4f"), ui::shown(a.axis.z, "%+.4f"));
  bool edited = false;
  if (ImGui::DragScalarN("r", ImGuiDataType_Double, &r.x, 3, 0.005f, &lo, &hi, "%+.4f")) {
    a.axis = r;  // (the model keeps it a unit vector)
    edited = true;
  }
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.75f);
  edited |= ui::slider_deg("θ", a.angle, 0.0, 360.0);
  ImGui::PopFont();
  if (edited) st.model.edit_axis_angle(a);
}

void edit_euler(AppState& st) {
  const RepState& rep = st.model.rep();
  const orient::EulerSequence& seq = rep.sequence();
  ui::explain("Three angles about coordinate axes, one after the other. A drag step is an angular velocity "
              "ω; the angles follow it through the Euler-rate relation, which fails at gimbal lock.");
  char f[160];
  const char a0 = orient::axis_name(seq.axes[0], seq.intrinsic), a1 = orient::axis_name(seq.axes[1], seq.intrinsic),
             a2 = orient::axis_name(seq.axes[2], seq.intrinsic);
  if (seq.intrinsic) ui::format(f, sizeof f, "R = R%c(a₁)·R%c(a₂)·R%c(a₃)", a0, a1, a2);
  else ui::format(f, sizeof f, "R = R%c(a₃)·R%c(a₂)·R%c(a₁)", a2, a1, a0);
  ui::formula(st.fonts.numbers, f);
  ui::formula(st.fonts.numbers, "ω = E(a)·ȧ   ⇒   ȧ = E(a)⁻¹·ω");
  sequence_selector(st);
  orient::Vec3<double> angles = rep.euler().angles;
  bool edited = false;
  const char* names[3] = {"a₁", "a₂", "a₃"};
  const char axes[3] = {a0, a1, a2};
  const bool demo_first = st.model.gimbal_demo().phase == GimbalDemo::Phase::TurnFirst;
  const bool demo_third = st.model.gimbal_demo().phase == GimbalDemo::Phase::TurnThird;
  ImGui::PushFont(st.fonts.numbers);
  for (int i = 0; i < 3; ++i) {
    char label[32];
    ui::format(label, sizeof label, "%s about %c", names[i], axes[i]);
    const bool lit = (i == 0 && demo_first) || (i == 2 && demo_third);
    if (lit) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(1.0f, 0.85f, 0.45f, 1.0f));
    ImGui::PushStyleColor(ImGuiCol_SliderGrab, ui::kAxis[static_cast<int>(seq.axes[static_cast<std::size_t>(i)])]);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
    edited |= ui::slider_deg(label, angles[i], -180.0, 180.0);
    ImGui::PopStyleColor(lit ? 2 : 1);
  }
  ImGui::PopFont();
  if (edited) st.model.edit_euler_angles(angles);  // (a slider moved stops the demo)
  const EulerStepInfo& step = rep.last_euler_step();
  if (step.substeps > 0) {
    if (step.jumped) ui::text_colored(ui::kAlarm, "last step: E singular, the angles JUMPED");
    else ui::text("last step: the angles moved %.1f× the airplane's turn", step.rate_gain);
  }
}

}  // namespace

void rep_selector(AppState& st) {
  ui::heading("Stored as   (keys 1–4)");
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  int k = 0;
  for (Rep r : kAllReps) {
    char label[64];
    ui::format(label, sizeof label, "%d  %s", k + 1,
                  r == Rep::Matrix ? "matrix" : r == Rep::Euler ? "Euler angles" : r == Rep::AxisAngle ? "axis-angle" : "quaternion");
    const bool selected = st.model.rep().rep() == r;
    if (selected) {
      ImGui::PushStyleColor(ImGuiCol_Button, ui::kAccent);
      ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ui::kAccent);
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 1, 1, 1));
    }
    if (ImGui::Button(label, ImVec2(w, 0))) select_rep(st, r);
    if (selected) ImGui::PopStyleColor(3);
    if (k % 2 == 0) ImGui::SameLine();
    ++k;
  }
}

void rep_editor(AppState& st) {
  switch (st.model.rep().rep()) {
    case Rep::Matrix: edit_matrix(st); break;
    case Rep::Euler: edit_euler(st); break;
    case Rep::AxisAngle: edit_axis_angle(st); break;
    case Rep::Quaternion: edit_quaternion(st); break;
  }
}

}  // namespace app
