#pragma once
// The interpolation race (issue 5 §1): keys A and B, t played / paused / scrubbed, the four
// methods of interpolation_model.hpp side by side (2 × 2 small multiples, keys as ghosts, the
// nose tip's trail), and a plot of angular speed against t with each method's max/min ratio.
#include <array>

#include "app/lecture/interpolation_model.hpp"
#include "app/lecture/view.hpp"

namespace app::lecture {

class InterpolationView : public View {
 public:
  const char* id() const override { return "interpolation"; }
  const char* title() const override { return "Interpolation race"; }
  void enter(AppState& st) override;
  void update(AppState& st) override;
  void panel(AppState& st) override;
  bool key(AppState& st, int key, bool shift) override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  void state(nlohmann::json& out) const override;

  void apply_preset(int i);
  // The speed curves for the current keys (recomputed when the keys change).
  const std::array<SpeedCurve, 4>& curves() const;

  InterpolationKeys keys;
  double t = 0.0;
  bool playing = true;
  double duration = 4.0;  // seconds from A to B
  int preset = -1;        // -1: keys set by hand
  int drag_key = 1;       // what a drag in the 3D view turns: 0 key A, 1 key B
  static constexpr double kHoldAtEnd = 1.0;  // seconds the race rests at B before restarting

 private:
  bool entered_ = false;
  bool was_dragging_ = false;
  double hold_ = 0.0;
  mutable InterpolationKeys cached_keys_{};
  mutable bool cache_valid_ = false;
  mutable std::array<SpeedCurve, 4> curves_{};
};

}  // namespace app::lecture
