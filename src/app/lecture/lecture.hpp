#pragma once
// Lecture mode: the lecture (Orientation Representation) in its
// order, one step per slide. PageDown / PageUp step; the panel's slide list jumps (two clicks
// reach any slide). Each step sets up the view, the orientation and overlays, and shows a
// two-line caption over the 3D view.
#include <optional>
#include <string>
#include <vector>

#include "app/lecture/setups.hpp"
#include "scene/scene.hpp"

namespace app {
struct AppState;
}

namespace app::lecture {

// The figure an Explore step adds to the app's frame (explore_figures.cpp), named in the slide
// list: a typed choice, so renaming a slide's heading cannot drop its figure.
enum class Figure {
  none,          // the app's own frame (its gimbal rings, the panel's numbers)
  basis,         // Rotation Matrices: the start's ghost, R's columns u, v, w as the body's axes
  axis_angle,    // r through the body and the θ arc, from the start's ghost
  vector_part,   // Quaternions: v = (x, y, z) as an arrow; a board: the table of 1, i, j, k, a vector as (0, u)
  normalization,  // Normalization / unit quaternions: a non-unit q through q v q* scales the body by ‖q‖²
                  // (a board: ‖q‖, the normalize button, the half angle on the unit circle); v along r
  quarter_turn,  // Example: the nose's quarter turn from x to y, seen from above
  criteria,      // Criteria: the five criteria and the four formats' numbers, beside one orientation
  operations,    // Operations: q₁, q₂, q₁ + q₂ and a·q as 4-vectors, the airplane at the normalized sum
};

struct Slide {
  const char* title;     // the lecture slide's heading
  const char* view;      // the view it opens ("explore": the app's own panel)
  const char* caption1;  // the claim, as the slide makes it
  const char* caption2;  // what to look at on the screen
  void (*setup)(AppState& st);  // the app's part: orientation, representation (nullptr: none)
  // The step's figure (golden image, docs picture): its animation this many seconds after the
  // step opens, advanced in fixed steps (1/60 s; at least the 2 frames ImGui needs to lay out).
  double figure_s;
  // The panel section the captions point at (a panel_anchor id, host.hpp), scrolled into view when
  // the step opens; nullptr: the panel opens at its top.
  const char* focus = nullptr;
  Figure figure = Figure::none;  // the Explore view's figure for this step (other views: none)
  ViewSetup view_setup = {};     // the view's part, its type the view's (View::set_up)
};

const std::vector<Slide>& slides();

// The step shown now as a scene's "lecture" key (screenshots embed it): slide, and the time into
// its animation — exact under --fixed-dt 1/60, the offscreen renderer's step. Empty when off.
std::optional<scene::LectureStep> current_step(const AppState& st);

// Opens slide i (clamped), lecture mode on: selects its view, runs its setup, then its view's.
void go_to_slide(AppState& st, int i);
void stop_lecture(AppState& st);

}  // namespace app::lecture
