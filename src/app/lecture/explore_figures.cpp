// The lecture's explore steps each with a figure of their own, drawn into Explore's one frame:
// the slide's claim in 3D, not only in the panel (drawn in lecture mode only, so a screenshot of
// Explore outside the lecture stays the frame `orientlab render` draws for its scene).
#include <cmath>
#include <string_view>

#include <glm/geometric.hpp>

#include "app/lecture/explore.hpp"
#include "app/lecture/host.hpp"
#include "orient/axis_angle.hpp"
#include "orient/quaternion.hpp"

namespace app::lecture {
namespace {

constexpr glm::vec4 kAxisColor{0.55f, 0.20f, 0.70f, 1.0f};    // r (the v-to-w view's purple)
constexpr glm::vec4 kVectorColor{0.92f, 0.47f, 0.0f, 1.0f};   // the quaternion's vector part v
constexpr glm::vec3 kStartGhost{0.55f, 0.55f, 0.60f};          // where the rotation started: the identity
constexpr double kArrow = 2.4;                                  // r and v drawn this long per unit (out of the fuselage)

// The arc `p` sweeps turning by `angle` about r (the slide's θ).
std::vector<glm::dvec3> angle_arc(const glm::dvec3& r, double angle, const glm::dvec3& p) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k <= 48; ++k) {
    const auto q = orient::quat_from_axis_angle(orient::AxisAngle<double>{r, angle * k / 48.0});
    out.push_back(orient::rotate(q, orient::Vec3<double>(p)));
  }
  return out;
}

// The same from a point `radius` from r, square to it.
std::vector<glm::dvec3> angle_arc(const glm::dvec3& r, double angle, double radius) {
  const glm::dvec3 e = std::abs(r.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return angle_arc(r, angle, radius * glm::normalize(glm::cross(r, e)));
}

void start_ghost(render::FrameDesc& f) { f.ghosts.push_back({glm::dmat3(1.0), kStartGhost, 0.22f}); }

}  // namespace

void add_slide_figure(const AppState& st, render::FrameDesc& f) {
  const ViewHost* h = host_if_any(st);
  if (h == nullptr || !h->lecture.on) return;
  const std::string_view slide = slides()[static_cast<std::size_t>(h->lecture.slide)].title;
  const orient::Quat<double> q = st.rep.rotation();
  const orient::AxisAngle<double> aa = orient::axis_angle_from_quat(q);
  const glm::dvec3 r = aa.axis;
  if (slide == "Rotation Matrices") {
    start_ghost(f);  // R's columns u, v, w: where the world's x, y, z (the ghost's axes) went
  } else if (slide == "Axis-Angle Representation") {
    start_ghost(f);  // from the start, θ about r
    f.trails.push_back({kAxisColor, {-kArrow * r, kArrow * r}, 5.0f});
    f.trails.push_back({kAxisColor, angle_arc(r, aa.angle, 0.9), 4.0f});
  } else if (slide == "Quaternions") {
    // q = (w, v): the vector part as an arrow from the centre (w = cos θ/2 is its scalar partner).
    f.trails.push_back({kVectorColor, {glm::dvec3(0.0), kArrow * glm::dvec3(q.x, q.y, q.z)}, 9.0f});
  } else if (slide == "Unit Quaternions as Rotations") {
    // q = (cos θ/2, sin θ/2 r): v lies along r, shorter by sin θ/2; the half angle's arc beside θ's.
    f.trails.push_back({glm::vec4(glm::vec3(kAxisColor), 0.55f), {glm::dvec3(0.0), kArrow * r}, 3.0f});
    f.trails.push_back({kVectorColor, {glm::dvec3(0.0), kArrow * std::sin(aa.angle / 2) * r}, 8.0f});
    f.trails.push_back({kVectorColor, angle_arc(r, aa.angle / 2, 0.6), 4.0f});
  } else if (slide == "Example: 90° about z") {
    // The quarter turn from the start: the nose's path from world x to world y, seen from above.
    start_ghost(f);
    f.trails.push_back({kAxisColor, angle_arc(glm::dvec3(0, 0, 1), std::acos(0.0), glm::dvec3(1.25, 0, 0)), 5.0f});
    f.camera.pitch_deg = 62.0;
  }
}

}  // namespace app::lecture
