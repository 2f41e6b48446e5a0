#pragma once
// Shoemake's arcball (Graphics Interface '92): the mesh sits in a glass ball drawn on the screen;
// a drag from point v to point w on the ball turns it about r = v̂ × ŵ.
//
// Angle choice (docs/demo-and-lecture.md): the lecture's rotation taking v to w
// (slide "Axis-Angle Representation": r = v̂ × ŵ, θ = acos v̂·ŵ) rotates by θ; Shoemake rotates by
// 2θ — the quaternion q = w v⁻¹ = (v̂·ŵ, v̂ × ŵ). We default to Shoemake's doubled angle because
// those quaternions *telescope*: the increments of a drag v0→v1→…→vn multiply to vn v0⁻¹, so the
// result depends only on where the drag started and where it is now. Dragging back to the start
// restores the orientation exactly (no hysteresis), which matters here: the app composes one
// increment per frame in the selected representation, and any drift seen must come from that
// representation's arithmetic, not from the mouse path. The single angle keeps the point under the
// cursor under the cursor, but a closed mouse loop leaves a net rotation; it is offered as an option.
//
// Coordinates: "ball" coordinates are the camera's — x right, y up, z toward the viewer — with the
// ball's radius 1. Screen pixels have y down. The arcball knows no GL and no window.
#include <array>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace app {

// A rotation increment in camera coordinates: unit axis, angle in radians (right-handed).
struct BallRotation {
  glm::dvec3 axis{1.0, 0.0, 0.0};
  double angle = 0.0;
};

enum class ArcAngle { Doubled, Single };  // Shoemake's 2θ (default) or the lecture's θ

class Arcball {
 public:
  // The ball's circle on screen, in pixels.
  void set_circle(glm::dvec2 center_px, double radius_px);
  glm::dvec2 center() const { return center_; }
  double radius() const { return radius_; }

  void set_arc_angle(ArcAngle a) { arc_angle_ = a; }
  ArcAngle arc_angle() const { return arc_angle_; }

  // Screen point → point on the unit ball (camera coordinates). Outside the circle the point is
  // pulled onto the rim (z = 0), so a drag around the outside spins about the view axis.
  glm::dvec3 ball_point(glm::dvec2 cursor_px) const;

  // Starts a drag. With constraint axes (unit, camera coordinates; e.g. the body's, the world's or
  // the camera's axes), the drag is constrained to the axis whose great circle is nearest the
  // starting point (Shoemake's constraint sets), and every increment turns about that axis.
  void begin(glm::dvec2 cursor_px, const std::array<glm::dvec3, 3>* constraint_axes = nullptr);
  // Moves the drag to cursor_px; returns the increment since the previous point.
  BallRotation drag(glm::dvec2 cursor_px);
  void end();

  bool dragging() const { return dragging_; }
  // For drawing the drag arc: where the drag started and where it is now (on the ball).
  glm::dvec3 start_point() const { return start_; }
  glm::dvec3 current_point() const { return current_; }
  // The constraint axis in use (camera coordinates), if any, and its index in the set.
  std::optional<glm::dvec3> constraint_axis() const { return constraint_; }
  int constraint_index() const { return constraint_index_; }

 private:
  glm::dvec3 constrained(glm::dvec3 p) const;

  glm::dvec2 center_{0.0, 0.0};
  double radius_ = 1.0;
  ArcAngle arc_angle_ = ArcAngle::Doubled;
  bool dragging_ = false;
  glm::dvec3 start_{0.0, 0.0, 1.0};
  glm::dvec3 previous_{0.0, 0.0, 1.0};
  glm::dvec3 current_{0.0, 0.0, 1.0};
  std::optional<glm::dvec3> constraint_;
  int constraint_index_ = -1;
};

// Shoemake's ConstrainToAxis: the point of the great circle perpendicular to `axis` nearest to p,
// taken on the front hemisphere (z ≥ 0) so the constrained drag stays under the cursor.
glm::dvec3 constrain_to_axis(glm::dvec3 p, glm::dvec3 axis);

}  // namespace app
