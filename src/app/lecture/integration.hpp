#pragma once
// The integration race: exact, matrix, quaternion and Euler integrators side by side
// (2 × 2 small multiples, the exact rotation as a ghost in each), the same ω and step h, the
// renormalize toggles, and the drift and angle-error plots. ω may vary in time (a wobbling rate,
// a precessing axis); the exact tile draws ω(t) as a purple line with the path of its tip.
#include "app/lecture/integration_model.hpp"
#include "app/lecture/view.hpp"

namespace app::lecture {

class IntegrationView : public View {
 public:
  const char* id() const override { return "integration"; }
  const char* title() const override { return "Integration race"; }
  void enter(AppState& st) override;
  void update(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<KeyBinding> bindings() override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  void state(nlohmann::json& out) const override;

  void apply_preset(AppState& st, int i);

  IntegrationRace race;
  bool playing = true;
  double steps_per_second = 50.0;  // simulation steps of h per wall-clock second
  double max_time = 120.0;         // simulated seconds before it restarts by itself (or ‖RᵀR − I‖ > 3)
  int preset = 0;

 private:
  void omega_controls(AppState& st);
  void add_omega_arrow(render::FrameDesc& f) const;
  static glm::dvec3 omega_tip(const float w[3]);  // where ω's arrow ends (its length grows with |ω|)
  std::vector<FitPoint> race_fit(float ui_scale) const;
  // The tiles' fit points for the settings they were sampled from (ω(t) and the start q₀, the UI
  // scale): refreshed by update() when those change, used by tiles() while they still match.
  struct FitCache {
    orient::PrecessingSpin<double> profile;
    orient::Quat<double> start;
    float ui_scale = 0;
    std::vector<FitPoint> points;
    std::uint64_t generation = 0;
  };
  bool fit_cache_matches(float ui_scale) const;
  FitCache fit_cache_;

  bool entered_ = false;
  int open_varying_ = -1;  // the ω(t) section: 1 open it, 0 fold it at the next panel, -1 leave it
  double step_debt_ = 0.0;
  std::deque<glm::dvec3> trail_[4];  // nose tips: exact, matrix, quaternion, Euler
};

}  // namespace app::lecture
