#pragma once
// The interpolation race: keys A and B, t played / paused / scrubbed, the four
// methods of interpolation_model.hpp side by side (2 × 2 small multiples, keys as ghosts, the
// nose tip's trail), and a plot of angular speed against t with each method's max/min ratio.
// With more keys (chain_mode): piecewise SLERP beside SQUAD, and their angular velocity at the keys.
#include <array>
#include <vector>

#include "app/lecture/interpolation_model.hpp"
#include "app/lecture/view.hpp"

namespace app::lecture {

// One colour per method, used for its tile caption, trail and plot line.
inline constexpr glm::vec4 kMethodColor[4] = {{0.85f, 0.33f, 0.10f, 1.0f},   // matrix lerp: orange
                                              {0.15f, 0.55f, 0.20f, 1.0f},   // Euler lerp: green
                                              {0.55f, 0.20f, 0.70f, 1.0f},   // NLERP: purple
                                              {0.10f, 0.35f, 0.85f, 1.0f}};  // SLERP: blue

class InterpolationView : public View {
 public:
  const char* id() const override { return "interpolation"; }
  const char* title() const override { return "Interpolation race"; }
  void enter(AppState& st) override;
  void update(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<KeyBinding> bindings() override;
  std::vector<std::string> mouse_hints() const override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  bool tiled() const override { return !arc_figure || chain_mode; }
  void draw_board(AppState& st, ImDrawList* dl, const std::vector<Tile>& tiles) const override;
  void state(nlohmann::json& out) const override;

  void apply_preset(int i);
  void apply_chain_preset(int i);
  // The speed curves for the current keys (recomputed when the keys change).
  const std::array<SpeedCurve, 4>& curves() const;

  InterpolationKeys keys;
  double t = 0.0;
  bool playing = true;
  double duration = 4.0;  // seconds from A to B
  int preset = -1;        // -1: keys set by hand
  int drag_key = 1;       // what a drag in the 3D view turns: 0 key A, 1 key B
  // Matrix lerp beside SLERP only, two tiles twice the size (slide "matrix lerp": the squash must
  // read on a projector); otherwise all four methods 2 × 2.
  bool pair = false;
  // SLERP alone at the left, and right of it the plane of q_A and q_B (the great arc beside the
  // chord, SLERP's and NLERP's equal-t points) over the two methods' angular speed (slide "SLERP").
  bool arc_figure = false;
  static constexpr double kArcTileShare = 0.45;  // of the view's width: the SLERP tile's

  // More than two keys (interpolation_chain.cpp): piecewise SLERP beside SQUAD through `chain`,
  // t ∈ [0, 1] over all of it; a drag turns the key nearest t.
  bool chain_mode = false;
  std::vector<orient::Quat<double>> chain;
  int chain_preset = -1;  // -1: keys turned by hand
  struct ChainFigures {
    std::array<SpeedCurve, 2> curves;
    std::array<std::vector<double>, 2> jumps;  // velocity_jumps per method
  };
  const ChainFigures& chain_figures() const;
  static constexpr double kHoldAtEnd = 1.0;  // seconds the race rests at B before restarting

 private:
  // What the race's tiles fit their camera to (Tile::fit): the method's body at every t and its nose
  // path (no zoom while playing), cached.
  const std::vector<FitPoint>& race_fit(Method m, float ui_scale) const;
  const std::vector<FitPoint>& chain_fit(float ui_scale) const;
  void chain_panel(AppState& st);
  std::vector<Tile> chain_tiles(const AppState& st, int width, int height) const;
  void chain_state(nlohmann::json& out) const;
  bool chain_drag(AppState& st, bool dragging);  // true: the drag belongs to the chain

  bool entered_ = false;
  int chain_drag_key_ = -1;
  mutable std::vector<orient::Quat<double>> cached_chain_;
  mutable ChainFigures chain_figures_{};
  struct FitCache {  // race_fit's and chain_fit's: what they were computed for
    InterpolationKeys keys{};
    std::vector<orient::Quat<double>> chain;
    bool pair = false;
    float ui_scale = -1.0f;
    std::vector<FitPoint> points;
  };
  mutable std::array<FitCache, 4> race_fit_;
  mutable FitCache chain_fit_;
  bool was_dragging_ = false;
  double hold_ = 0.0;
  mutable InterpolationKeys cached_keys_{};
  mutable bool cache_valid_ = false;
  mutable std::array<SpeedCurve, 4> curves_{};
};

}  // namespace app::lecture
