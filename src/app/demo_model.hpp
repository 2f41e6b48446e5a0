#pragma once
// The demo's model: what the window, the offscreen frames and the browser show, with no GL, no
// ImGui and no window — the orientation stored in the selected representation (rep_state.hpp),
// the arcball and its lag, the gimbal-lock demonstration, the camera and the scene, and where the
// lecture is. It changes only through its commands (select a representation, apply an increment,
// press / move / release the arcball, reset, open a slide …); the front ends' input, panels and
// views send them and read the rest back through the const accessors. Unit-tested without a
// display (tests/app/demo_model_test.cpp).
#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "app/arcball.hpp"
#include "app/rep_state.hpp"
#include "orient/types.hpp"
#include "render/frame.hpp"
#include "render/frame_from_scene.hpp"
#include "scene/scene.hpp"

namespace app {

// Shoemake's constraint sets for shift-drag.
enum class ConstraintSet { Body = 0, World = 1, Camera = 2 };

struct ArcballPrefs {
  ArcAngle arc_angle = ArcAngle::Doubled;
  ConstraintSet constraint_set = ConstraintSet::Body;
  float lag = 0.0f;     // 0 = none; else the fraction of the remaining turn left for the next frame
  bool fling = false;   // keep spinning after a release with motion (off: a lecture needs stillness)
  bool operator==(const ArcballPrefs&) const = default;
};

// The one-click gimbal-lock demonstration.
struct GimbalDemo {
  enum class Phase { Idle, IntoLock, TurnFirst, TurnThird, Locked };
  Phase phase = Phase::Idle;
  double phase_time = 0.0;           // seconds into the current phase
  orient::Vec3<double> start{0.0};   // angles when the demo started
  orient::Vec3<double> locked{0.0};  // the angles at the lock
  bool running() const { return phase != Phase::Idle && phase != Phase::Locked; }
};

// The tile a drag began in (a view's small multiples; Explore's one frame): its ball, drawn only
// inside it, and its camera, which turns the ball's increments into the world (lecture/tile_ball.cpp).
struct BallTile {
  int index = -1;                        // in the view's tiles; −1: the whole 3D view
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window coordinates
  render::Camera camera;                 // the tile's (camera_to_world: its right, up, toward the viewer)
};

// A finished drag (tests check a drag right turned the near side right in its tile).
struct DragRecord {
  BallTile tile;
  orient::Quat<double> before, after;  // the stored rotation before its first increment, at release
  bool turned = false;                 // it has had an increment (before is set)
};

// A representation switch, with the rotation before and after (tests check it does not jump).
struct RepSwitch {
  Rep to;
  orient::Quat<double> before, after;
};

// Where the lecture is: on or off, the slide, and the time (the model's clock) it opened at.
struct LecturePosition {
  bool on = false;
  int slide = 0;
  double opened_at = 0;
};

// Gimbal analysis of the current Euler angles (degrees to the singularity, condition number).
struct GimbalStatus {
  bool euler = false;          // Euler angles are the storage
  double distance_deg = 90.0;  // middle angle to its singular value
  double condition = 1.0;      // of the Euler-rate matrix E (∞ at lock)
  bool locked = false;         // within kGimbalLockDisplayDeg
  bool near = false;           // within kGimbalNearDeg
};

inline constexpr double kGimbalLockDisplayDeg = render::kRingsLockedWithinDeg;  // "locked": rings and panel
inline constexpr double kBallShare = 0.42;  // the arcball's radius, of its area's shorter side
inline constexpr double kGimbalNearDeg = 15.0;           // "approaching" warning
inline constexpr std::size_t kConditionSamples = 240;    // the panel's cond E plot: the last 8 s,
inline constexpr double kConditionSampleS = 1.0 / 30.0;  // a sample every 1/30 s

// Camera coordinates in the world: columns right, up, toward the viewer (render/frame.hpp's orbit).
glm::dmat3 camera_to_world(const scene::Camera& c);
glm::dmat3 camera_to_world(const render::Camera& c);

class DemoModel {
 public:
  // --- reads
  const scene::Scene& scene() const { return scene_; }  // body = the live orientation (after sync_scene)
  const scene::Scene& start_scene() const { return start_scene_; }  // as loaded (reset returns to it)
  const RepState& rep() const { return rep_; }
  bool gimbal_rings() const { return gimbal_rings_; }  // shown while the Euler angles are the storage
  const Arcball& arcball() const { return arcball_; }
  const ArcballPrefs& arc_prefs() const { return arc_prefs_; }
  const BallTile& ball_tile() const { return ball_tile_; }
  const std::vector<DragRecord>& drags() const { return drags_; }
  glm::dvec2 cursor() const { return cursor_; }  // where the last press or move was (window coordinates)
  // The lagged rotation actually drawn, and the stored one it follows.
  const orient::Quat<double>& shown() const { return shown_; }
  const orient::Quat<double>& shown_target() const { return shown_target_; }
  bool lagging() const;
  const glm::dvec3& spin() const { return spin_; }  // world rad/s (fling)
  bool spinning() const;
  const GimbalDemo& gimbal_demo() const { return demo_; }
  GimbalStatus gimbal_status() const;
  const std::deque<float>& condition_history() const { return condition_history_; }  // log10 cond E
  const std::deque<float>& rate_gain_history() const { return rate_gain_history_; }  // |Δa| / |ω|
  const std::vector<RepSwitch>& rep_switches() const { return rep_switches_; }
  const LecturePosition& lecture() const { return lecture_; }

  // --- commands
  // A scene to show: its body in the representation it is written in (scene_bridge.hpp), its camera
  // and overlays; also what reset() returns to. Throws (nothing changed) if its body cannot be read.
  void load(const scene::Scene& s, std::string* note = nullptr);
  // Selects the representation the orientation is stored in (the same rotation); returns what the
  // switch did, for a toast ("" if nothing changed).
  std::string select_rep(Rep r);
  void set_sequence(const orient::EulerSequence& seq);  // stops the demo; the same orientation
  // A world-frame increment in the selected representation's arithmetic (rep_state.hpp).
  void apply_world_increment(const glm::dvec3& axis, double angle);
  // The stored numbers replaced by a rotation, drawn at once (no lag) …
  void jump_to(const orient::Quat<double>& q);
  // … and nothing moving on its own (the gimbal demo and a fling stopped).
  void place(const orient::Quat<double>& q);
  // The drawn rotation caught up with the stored one (the lag skipped).
  void catch_up();
  // The stored numbers replaced by a rotation; the lag still catches up with it.
  void set_rotation(const orient::Quat<double>& q);
  // The panel's edits of the stored numbers, taken as they are (a matrix may stop being a rotation,
  // a quaternion a unit one: the lecture's point).
  void edit_matrix(const orient::Mat3<double>& m);
  void edit_quat(const orient::Quat<double>& q);
  void edit_axis_angle(const orient::AxisAngle<double>& a);
  void edit_euler_angles(const orient::Vec3<double>& angles);  // stops the demo
  void set_reorthonormalize(bool on) { rep_.reorthonormalize = on; }
  void set_normalize_quat(bool on) { rep_.normalize_quat = on; }
  void orthonormalize_now();  // R ← its polar factor; throws orient::InvalidRotation for a singular R
  void normalize_now();       // q ← q / ‖q‖ (a zero q stays)
  // Back to the start scene's orientation and camera, in the representation selected now.
  void reset();
  void show_gimbal_rings(bool on) { gimbal_rings_ = on; }
  // Into the lock from the current angles, then the two turns; selects the Euler angles first
  // (returns select_rep's words).
  std::string start_gimbal_demo();
  void stop_gimbal_demo();   // stops where it is: a click during the demo must not jump
  void stop_spin();          // a fling stops
  void set_arc_prefs(const ArcballPrefs& p);
  // The arcball: the ball of an area (window coordinates: centred on it, kBallShare of its shorter
  // side; not during a drag), a press in `tile` (the ball becomes the tile's; constrained: to the
  // nearest axis of the chosen set), the cursor moved, the button released.
  void set_ball(const BallTile& area);
  void press(glm::dvec2 cursor, const BallTile& tile, bool constrained, double now);
  void move(glm::dvec2 cursor, double now);
  void release(double now);
  // The camera: orbited (degrees, pitch kept within ±89°) and zoomed (wheel steps, 0.9 each).
  void orbit(double yaw_deg, double pitch_deg);
  void zoom(double wheel);
  // The scene as the frame draws it: the live orientation, the picture's size and line scale.
  void sync_scene(int width, int height, double line_scale);
  // Lecture mode: slide i opened at `now`, or left.
  void open_slide(int i, double now);
  void leave_lecture() { lecture_.on = false; }
  // dt seconds of what moves by itself, ending at `now`: the gimbal demo, the fling, the lag, the
  // condition-number history.
  void step(double dt, double now);

 private:
  std::array<glm::dvec3, 3> constraint_axes() const;
  void step_gimbal_demo(double dt);
  void sample_condition(double now);

  scene::Scene scene_, start_scene_;
  RepState rep_;
  bool gimbal_rings_ = true;
  Arcball arcball_;
  ArcballPrefs arc_prefs_;
  BallTile ball_tile_;
  DragRecord drag_now_;
  std::vector<DragRecord> drags_;
  glm::dvec2 cursor_{0.0};
  double last_drag_time_ = 0.0;
  orient::Quat<double> shown_{1.0, 0.0, 0.0, 0.0};
  orient::Quat<double> shown_target_{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 spin_{0.0};
  GimbalDemo demo_;
  std::deque<float> condition_history_;
  double condition_sampled_until_ = 0.0;  // the time of its next sample
  std::deque<float> rate_gain_history_;
  std::vector<RepSwitch> rep_switches_;
  LecturePosition lecture_;
};

}  // namespace app
