#pragma once
// The live representation ↔ the scene state's orientation (scene/scene.hpp, the calculator's REP
// names), so a screenshot's embedded state re-renders the same picture and a scene file opens in
// the representation it was written in.
#include <string>

#include "app/rep_state.hpp"
#include "scene/scene.hpp"

namespace app {

// The stored numbers as a scene orientation: matrix (row-major), euler-SEQ, axis-angle or quat,
// angles in degrees. A stored matrix that is no longer a rotation (edited by hand) cannot be a
// scene orientation: its nearest rotation is written instead and *note says so.
scene::Orientation orientation_of(const RepState& rep, std::string* note = nullptr);

// Opens the scene's body in the representation it is written in (matrix → matrix, euler-SEQ →
// Euler with exactly those angles, axis-angle / rotvec → axis-angle, quat → quaternion). An
// interpolation or integration body is taken at its current point, as a quaternion; *note says so.
void load_body(RepState& rep, const scene::Scene& s, std::string* note = nullptr);

}  // namespace app
