#include "app/arcball.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "orient/rotation_between.hpp"

namespace app {

void Arcball::set_circle(glm::dvec2 center_px, double radius_px) {
  center_ = center_px;
  radius_ = radius_px > 1.0 ? radius_px : 1.0;
}

glm::dvec3 Arcball::ball_point(glm::dvec2 cursor_px) const {
  // Screen y grows downward; the ball's y grows upward.
  const double x = (cursor_px.x - center_.x) / radius_;
  const double y = -(cursor_px.y - center_.y) / radius_;
  const double r2 = x * x + y * y;
  if (r2 > 1.0) {
    const double r = std::sqrt(r2);
    return {x / r, y / r, 0.0};
  }
  return {x, y, std::sqrt(1.0 - r2)};
}

glm::dvec3 constrain_to_axis(glm::dvec3 p, glm::dvec3 axis) {
  glm::dvec3 on_plane = p - axis * glm::dot(axis, p);
  const double n = glm::length(on_plane);
  if (n > 1e-9) {
    if (on_plane.z < 0.0) on_plane = -on_plane;
    return on_plane / n;
  }
  // p is on the axis itself: any point of the circle will do; pick one in the screen plane.
  if (std::abs(axis.z) > 1.0 - 1e-9) return {1.0, 0.0, 0.0};
  return glm::normalize(glm::dvec3{-axis.y, axis.x, 0.0});
}

glm::dvec3 Arcball::constrained(glm::dvec3 p) const {
  return constraint_ ? constrain_to_axis(p, *constraint_) : p;
}

void Arcball::begin(glm::dvec2 cursor_px, const std::array<glm::dvec3, 3>* constraint_axes) {
  dragging_ = true;
  constraint_.reset();
  constraint_index_ = -1;
  const glm::dvec3 p = ball_point(cursor_px);
  if (constraint_axes) {
    // Shoemake: the nearest constraint circle is the one whose constrained point is closest to p.
    double best = -2.0;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 a = glm::normalize((*constraint_axes)[static_cast<std::size_t>(i)]);
      const double d = glm::dot(constrain_to_axis(p, a), p);
      if (d > best) {
        best = d;
        constraint_ = a;
        constraint_index_ = i;
      }
    }
  }
  start_ = previous_ = current_ = constrained(p);
}

BallRotation Arcball::drag(glm::dvec2 cursor_px) {
  if (!dragging_) return {};
  current_ = constrained(ball_point(cursor_px));
  // The lecture's rotation taking v to w (slide "Axis-Angle Representation").
  const orient::AxisAngle<double> aa = orient::rotation_between(previous_, current_);
  BallRotation inc{aa.axis, aa.angle};
  previous_ = current_;
  if (constraint_ && inc.angle > 0.0) {
    // Both points lie on the circle perpendicular to the axis: the increment turns about ±axis
    // exactly; snap it so rounding cannot tilt the axis.
    inc.axis = glm::dot(inc.axis, *constraint_) >= 0.0 ? *constraint_ : -*constraint_;
  }
  if (arc_angle_ == ArcAngle::Doubled) inc.angle *= 2.0;
  return inc;
}

void Arcball::end() {
  dragging_ = false;
  constraint_.reset();
  constraint_index_ = -1;
}

}  // namespace app
