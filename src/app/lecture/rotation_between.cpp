// The rotation taking v to w: r = v × w, θ = arccos(v · w), drawn and applied.
#include "app/lecture/rotation_between.hpp"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/convert.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_between.hpp"

namespace app::lecture {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr glm::vec4 kV{0.15f, 0.55f, 0.20f, 1.0f}, kW{0.85f, 0.33f, 0.10f, 1.0f}, kR{0.55f, 0.20f, 0.70f, 1.0f};
constexpr double kLen = 1.35;  // the vectors' drawn length (outside the airplane)

}  // namespace

glm::dvec3 RotationBetweenView::w_of(const AppState& st) const {
  return glm::dmat3(orient::matrix_from_quat(st.rep.rotation())) * glm::normalize(v);
}

void RotationBetweenView::enter(AppState& st) {
  // Start with w a clear 100° from v, unless the orientation already moves v somewhere.
  if (glm::length(w_of(st) - glm::normalize(v)) < 1e-6)
    st.rep.set_rotation(orient::quat_from_axis_angle(orient::AxisAngle<double>{glm::normalize(glm::dvec3(0.2, 0.3, 1.0)), 1.75}));
  st.shown = st.shown_target = st.rep.rotation();
}

void RotationBetweenView::panel(AppState& st) {
  ui::heading("The rotation taking v to w");
  ui::explain("Drag in the 3D view to move w over the sphere (w = R v for the app's orientation R). "
              "The axis is r = v × w (purple), the angle θ = arccos(v · w), and the airplane turns by "
              "(r, θ) — the arcball does exactly this for every mouse step.");
  float vf[3] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
  if (ImGui::DragFloat3("v", vf, 0.01f, -1.0f, 1.0f, "%.2f")) {
    const glm::dvec3 nv(vf[0], vf[1], vf[2]);
    if (glm::length(nv) > 1e-3) v = nv;
  }
  const glm::dvec3 vh = glm::normalize(v), wh = w_of(st);
  const orient::AxisAngle<double> aa = orient::rotation_between(orient::Vec3<double>(vh), orient::Vec3<double>(wh));
  const glm::dvec3 cr = glm::cross(vh, wh);
  ImGui::PushFont(st.fonts.numbers);
  ImGui::Text("v      = (%+.3f, %+.3f, %+.3f)", vh.x, vh.y, vh.z);
  ImGui::Text("w      = (%+.3f, %+.3f, %+.3f)", wh.x, wh.y, wh.z);
  ImGui::Text("v × w  = (%+.3f, %+.3f, %+.3f)", cr.x, cr.y, cr.z);
  ImGui::Text("r      = (%+.3f, %+.3f, %+.3f)", aa.axis.x, aa.axis.y, aa.axis.z);
  ImGui::Text("v · w  = %+.4f   θ = %.1f°", glm::dot(vh, wh), aa.angle * kRadToDeg);
  ImGui::PopFont();
  ui::explain("v and w are taken as unit vectors. ‖v × w‖ = sin θ, so r is v × w normalized; parallel vectors (θ = 0) have no axis and "
              "opposite ones (θ = 180°) any axis perpendicular to v — orientlab handles both.");
}

std::vector<Tile> RotationBetweenView::tiles(const AppState& st, int width, int height) const {
  const glm::dvec3 vh = glm::normalize(v), wh = w_of(st);
  const orient::AxisAngle<double> aa = orient::rotation_between(orient::Vec3<double>(vh), orient::Vec3<double>(wh));
  std::vector<Tile> out(1);
  Tile& t = out[0];
  t.frame = tile_frame(st, width, height);
  t.frame.camera.distance = st.scene.camera.distance;
  t.frame.body = glm::dmat3(orient::matrix_from_axis_angle(aa));
  t.frame.body_axes = false;  // v, w and r are the arrows here
  t.frame.ghosts.push_back({glm::dmat3(1.0), glm::vec3(0.55f, 0.55f, 0.6f), 0.22f});
  t.frame.trails.push_back({kV, {glm::dvec3(0.0), kLen * vh}, 7.0f});
  t.frame.trails.push_back({kW, {glm::dvec3(0.0), kLen * wh}, 7.0f});
  t.frame.trails.push_back({kR, {-kLen * glm::dvec3(aa.axis), kLen * glm::dvec3(aa.axis)}, 5.0f});
  render::Trail arc{glm::vec4(0.2f, 0.2f, 0.25f, 0.8f), {}, 4.0f};
  for (int i = 0; i <= 48; ++i) {
    const double a = aa.angle * i / 48.0;
    arc.points.push_back(kLen * glm::dmat3(orient::matrix_from_axis_angle(orient::AxisAngle<double>{aa.axis, a})) * vh);
  }
  t.frame.trails.push_back(std::move(arc));
  t.label = "r = v × w,  θ = arccos(v · w)";
  t.color = kR;
  char buf[128];
  std::snprintf(buf, sizeof buf, "v green, w orange, r purple: θ = %.1f°", aa.angle * kRadToDeg);
  t.note = buf;
  lay_out(out, width, height);
  return out;
}

void RotationBetweenView::state(nlohmann::json& out) const {
  out["v"] = {v.x, v.y, v.z};
}

}  // namespace app::lecture
