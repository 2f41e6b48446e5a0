#pragma once
// What a lecture step sets in the view it opens: one plain struct per view that slides set up,
// chosen by type (Slide::view_setup), so the slide list names no view's members and casts no view.
// Each view takes its own alternative in View::set_up; a view no slide sets up needs none.
#include <array>
#include <variant>

#include <glm/vec3.hpp>

namespace app::lecture {

// Euler angles step by step (euler_steps.hpp): the three angles (degrees about z, y, x), the
// animation's position (0 → 3: one rotation after another), playing.
struct EulerStepsSetup {
  std::array<double, 3> deg{60.0, -35.0, 50.0};
  double s = 0.0;
  bool playing = true;
};

// The rotation taking v to w (rotation_between.hpp): its default v and w, v, w, r and θ all in sight.
struct RotationBetweenSetup {};

// Quaternion algebra (quaternion.hpp): its layout, q₁ and q₂ (axis 0/1/2 = x/y/z, degrees), the
// vector v, the animation (0 → 1 the first rotation, 1 → 2 the second), and the column of R whose
// terms the to_matrix layout writes out.
enum class QuaternionLayout { algebra, two_step, to_matrix };
struct QuaternionSetup {
  QuaternionLayout layout = QuaternionLayout::algebra;
  int term_column = 0;
  int axis1 = 0;
  double deg1 = 90;
  int axis2 = 2;
  double deg2 = 90;
  glm::dvec3 v{1.0, 0.0, 0.0};
  bool playing = true;
  double s = 0.0;
};

// The interpolation race (interpolation.hpp): two keys from a preset (the shorter arc or not),
// all four methods, matrix lerp beside SLERP (pair) or SLERP beside the plane of its keys
// (arc_figure), t and playing; or, with chain_preset ≥ 0,
// more keys (SQUAD beside piecewise SLERP) from that chain preset, playing.
struct InterpolationSetup {
  int preset = 0;
  bool shortest = true;
  bool playing = true;
  double t = 0.0;
  bool pair = false;
  bool arc_figure = false;
  int chain_preset = -1;
};

// Quaternion negation (negation.hpp): q beside −q, from the start, playing.
struct NegationSetup {};

// The integration race (integration.hpp): a preset, the renormalizing toggles, the steps per second.
struct IntegrationSetup {
  int preset = 0;
  bool renormalize = false;  // q normalized and R re-orthonormalized after every step
  double steps_per_second = 50.0;
};

// The comparison (comparison.hpp): the table across the 3D view, beside one airplane.
struct ComparisonSetup {
  bool table_in_view = false;
};

// monostate: the view as it opens (Explore's steps: the app's orientation and representation only).
using ViewSetup = std::variant<std::monostate, EulerStepsSetup, RotationBetweenSetup, QuaternionSetup,
                               NegationSetup, InterpolationSetup, IntegrationSetup, ComparisonSetup>;

}  // namespace app::lecture
