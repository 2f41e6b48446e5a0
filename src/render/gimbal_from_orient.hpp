// Bridge from the math layer: the gimbal rings of an orient::Euler, locked as orient decides.
#pragma once

#include "orient/gimbal.hpp"
#include "orient/types.hpp"
#include "render/frame.hpp"

namespace render {

// Slide "Euler Angles": the rings of the sequence e.seq with angles e.angles (radians). The inner
// ring's frame equals orient::matrix_from_euler(e) for all 24 conventions (tested).
inline GimbalRings gimbal_rings(const orient::Euler<double>& e) {
  GimbalRings g;
  for (int i = 0; i < 3; ++i) {
    g.axes[static_cast<std::size_t>(i)] = static_cast<int>(e.seq.axes[static_cast<std::size_t>(i)]);
    g.angles_rad[static_cast<std::size_t>(i)] = e.angles[i];
  }
  g.intrinsic = e.seq.intrinsic;
  g.locked = orient::analyze_gimbal(e).locked;
  return g;
}

}  // namespace render
