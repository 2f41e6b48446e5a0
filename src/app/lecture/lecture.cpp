// The lecture's slides in order (shared/lecture/orientation-representation.md), each with the view
// that shows it and a two-line caption. docs/demo-and-lecture.md lists the mapping.
#include "app/lecture/lecture.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "app/app.hpp"
#include "app/lecture/comparison.hpp"
#include "app/lecture/euler_steps.hpp"
#include "app/lecture/explore.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/integration.hpp"
#include "app/lecture/interpolation.hpp"
#include "app/lecture/negation.hpp"
#include "app/lecture/quaternion.hpp"
#include "app/lecture/rotation_between.hpp"
#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/euler_sequence.hpp"

namespace app::lecture {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void set_orientation(AppState& st, const orient::Quat<double>& q) {
  stop_gimbal_demo(st);
  st.spin = glm::dvec3(0.0);
  st.rep.set_rotation(q);
  st.shown = st.shown_target = st.rep.rotation();
}

orient::Quat<double> zyx_deg(double yaw, double pitch, double roll) {
  return orient::quat_from_euler(orient::Euler<double>{orient::EulerSequence{}, {yaw * kDeg, pitch * kDeg, roll * kDeg}});
}

void explore(AppState& st, Rep rep, const orient::Quat<double>& q) {
  select_rep(st, rep);
  if (rep == Rep::Euler) {
    st.rep.set_sequence(orient::EulerSequence{});
    st.gimbal_rings = true;  // the captions point at the rings
  }
  set_orientation(st, q);
}

InterpolationView& interpolation(AppState& st) {
  return static_cast<InterpolationView&>(*host(st).current());
}
IntegrationView& integration(AppState& st) { return static_cast<IntegrationView&>(*host(st).current()); }

void quat(AppState& st, bool playing, glm::dvec3 v) {
  auto& q = static_cast<QuaternionView&>(*host(st).current());
  q.axis1 = 0;
  q.deg1 = 90;
  q.axis2 = 2;
  q.deg2 = 90;
  q.v = v;
  q.playing = playing;
  q.s = playing ? 0.0 : 2.0;
  q.layout = QuaternionView::Layout::algebra;
  q.term_column = 0;
}

void interp(AppState& st, int preset, bool shortest, bool playing, double t) {
  InterpolationView& v = interpolation(st);
  v.chain_mode = false;  // two keys (the SQUAD step turns more keys on)
  v.pair = false;        // all four methods (the matrix-lerp step shows two)
  v.arc_figure = false;  // (the SLERP step shows SLERP beside its plane)
  v.apply_preset(preset);
  v.keys.shortest = shortest;
  v.playing = playing;
  v.t = t;
}

const orient::Quat<double> kPose = zyx_deg(35, -20, 15);  // a pose that reads well: nose left, up a bit
// The Operations step's q₂ (its q₁ is 60° about x, explore_figures.cpp): 90° about z, so the
// normalized sum is a turn about neither axis.
constexpr double kNonUnitNorm = 1.3;  // the normalization step's ‖q‖: the airplane 1.69 times its size
// The negation step's q: 110° about an axis tilted off z, so the nose's two paths (θ one way,
// 360° − θ the other) read as arcs from the step's camera.
const orient::Quat<double> kNegationQ =
    orient::quat_from_axis_angle(orient::AxisAngle<double>{glm::normalize(glm::dvec3(0.25, 0.35, 1.0)), 110 * kDeg});
const orient::Quat<double> kOperandQ2 = orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 0, 1}, 90 * kDeg});

}  // namespace

// (In captions "\u00a0" is a no-break space: it holds a formula together where the band wraps.)
const std::vector<Slide>& slides() {
  static const std::vector<Slide> s{
      {"Objectives", "comparison", "Four orientation formats: matrix, Euler angles, axis-angle, quaternion",
       "One orientation, four tiles: each format with its own numbers, live — drag it",
       [](AppState& st) { explore(st, Rep::Quaternion, kPose); }, 0.0},
      {"Criteria for Orientation Formats", "explore", "Storage, composing, rotating vectors, interpolating, integrating",
       "Right: the lecture's five questions, each format's answer counted as `orientlab compare` does", [](AppState& st) { explore(st, Rep::Quaternion, kPose); },
       0.0, nullptr, Figure::criteria},
      {"Rotation Matrices", "explore", "The columns u, v, w are the body's orthonormal axes",
       "x red = nose, y green = left wing, z blue = fin; drag and watch ‖RᵀR − I‖",
       [](AppState& st) { explore(st, Rep::Matrix, kPose); }, 0.0, nullptr, Figure::basis},
      {"Euler Angles", "euler-steps", "Three rotations about coordinate axes, one after another (ZYX)",
       "Top: about the body's z, y', x'' = about the world's X, Y, Z, reversed. Bottom: ZYX is not XYZ",
       [](AppState& st) {
         auto& v = static_cast<EulerStepsView&>(*host(st).current());
         v = EulerStepsView{};  // its angles, from the first rotation, playing
       }, 3.0},
      {"Euler Angles: gimbal lock", "explore", "At the middle angle's singular value one degree of freedom is lost",
       "Watch the outer and inner rings become coplanar; then a₁ and a₃ turn about the same axis",
       [](AppState& st) {
         explore(st, Rep::Euler, kPose);
         start_gimbal_demo(st);
       }, 3.25},
      {"Axis-Angle Representation", "explore", "An axis r and an angle θ about it: 3 degrees of freedom",
       "Composition is not trivial: every drag goes through a conversion (the panel shows it: Tab)",
       [](AppState& st) { explore(st, Rep::AxisAngle, kPose); }, 0.0, nullptr, Figure::axis_angle},
      {"Axis-angle: the rotation taking v to w", "v-to-w", "r = v × w,  θ = arccos(v · w)",
       "Drag either tip, v (green) or w (orange); the airplane turns by θ about r (purple)", [](AppState& st) {
         select_rep(st, Rep::AxisAngle);
         static_cast<RotationBetweenView&>(*host(st).current()).m = VToW{};  // v, w, r, θ all in sight
         set_orientation(st, default_v_to_w());
       }, 0.0},
      {"Quaternions", "explore", "q = w + xi + yj + zk = (w, v): a scalar and a 3D vector",
       "Right: i, j, k multiplied by the Hamilton product; the orange arrow is q's vector part v",
       [](AppState& st) { explore(st, Rep::Quaternion, kPose); }, 0.0, nullptr, Figure::vector_part},
      {"Unit Quaternions as Rotations", "explore", "q = (cos θ/2, sin θ/2 r) with ‖q‖\u00a0=\u00a01",
       "A non-unit q (‖q‖ opens at 1.3): q\u00a0v\u00a0q* scales the airplane by ‖q‖²; Normalize snaps it back",
       [](AppState& st) {
         explore(st, Rep::Quaternion, kPose);
         st.rep.quat() = kNonUnitNorm * st.rep.quat();  // (the stored numbers: the drag keeps ‖q‖)
       }, 0.0, nullptr, Figure::normalization},
      {"Example: 90° about z", "explore", "q = (√2/2, 0, 0, √2/2): a quarter turn about z",
       "From the start's ghost the nose (x, red) turns from world x to world y, again and again", [](AppState& st) {
         explore(st, Rep::Quaternion, orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 0, 1}, 90 * kDeg}));
       }, 1.2, nullptr, Figure::quarter_turn},
      {"Quaternion Operations", "explore", "Added and scaled like 4-vectors: a(w,\u00a0x,\u00a0y,\u00a0z) = (aw,\u00a0ax,\u00a0ay,\u00a0az)",
       "Ghosts: q₁ (blue), q₂ (orange; drag to turn it). The airplane: (q₁\u00a0+\u00a0q₂)\u00a0/\u00a0‖q₁\u00a0+\u00a0q₂‖",
       [](AppState& st) { explore(st, Rep::Quaternion, kOperandQ2); }, 0.0, nullptr, Figure::operations},
      {"Quaternion Negation", "negation", "−q is the same rotation: 360°\u00a0−\u00a0θ about −r",
       "Left: q turns θ about r from the ghost; right: −q turns 360°\u00a0−\u00a0θ about −r, the other way, to the same airplane",
       [](AppState& st) {
         explore(st, Rep::Quaternion, kNegationQ);
         static_cast<NegationView&>(*host(st).current()) = NegationView{};  // from the start, playing
       }, 3.0},
      {"Quaternion Composition", "quaternion", "First q₁, then q₂ is q₂q₁: 16 multiplications, 12 additions",
       "Order matters: 90° about x then z (left) is not z then x (right)", [](AppState& st) { quat(st, true, {1, 0, 0}); }, 3.0},
      {"Quaternion Inverse", "quaternion", "q⁻¹ = (w, −v): negate the axis — inverting is fast",
       "Top left: q₁, then q₂ = q₁⁻¹ turns the airplane back to where it started: q₁⁻¹q₁ = (1, 0, 0, 0)",
       [](AppState& st) {
         quat(st, true, {1, 0, 0});
         auto& q = static_cast<QuaternionView&>(*host(st).current());
         q.axis2 = q.axis1;  // q₂ = q₁⁻¹: the same axis, the angle negated
         q.deg2 = -q.deg1;
       }, 3.0},
      {"Rotating Vectors with Quaternions", "quaternion", "v' = q v q⁻¹ with v = (0, x, y, z); then v'' = p v' p⁻¹ = (p q) v (p q)⁻¹",
       "Top: v turned by q (90° about x), then by p (90° about z). Below: p q at once, the same v''",
       [](AppState& st) {
         quat(st, false, {0, 1, 0.5});
         static_cast<QuaternionView&>(*host(st).current()).layout = QuaternionView::Layout::two_step;
       }, 0.0, kFocusRotateVector},
      {"Quaternion to Rotational Matrix", "quaternion", "Simplifying q v q⁻¹ gives R (1 − 2y² − 2z², 2xy − 2wz, …)",
       "A general q (40° about x, then 70° about y): each entry's term with q's numbers (C: next column); R v = q v q⁻¹",
       [](AppState& st) {
         quat(st, false, {0, 1, 0.5});
         auto& q = static_cast<QuaternionView&>(*host(st).current());
         q.layout = QuaternionView::Layout::to_matrix;
         q.term_column = 1;  // (column 1 is x after 40° about x: R₂₁ = 0; column 2 has no 0 or ±1)
         q.deg1 = 40;  // (not a quarter turn: no entry of R is ±1, one is 0)
         q.axis2 = 1;
         q.deg2 = 70;
       }, 0.0, kFocusRotateVector},
      {"Interpolating Rotations: matrix lerp", "interpolation", "(1 − t) M₁ + t M₂ is NOT a rotation",
       "Left: matrix lerp at t = ½, the airplane squashed nose to tail (det 0.18). Right: SLERP",
       [](AppState& st) {
         interp(st, 2, true, false, 0.5);
         interpolation(st).pair = true;
       }, 0.0},
      {"Quaternion Interpolations: LERP", "interpolation", "Normalized LERP is a rotation, but not at constant speed",
       "Dots at t = 0, 0.1, …, 1: NLERP's spread out in the middle, crowd at the ends (speed plot: Tab; E: all four)",
       [](AppState& st) {
         interp(st, 0, true, true, 0.0);
         host(st).enlarged = 2;  // kMethods: matrix lerp, Euler lerp, NLERP, SLERP
       }, 2.0},
      {"Quaternion Interpolations: SLERP", "interpolation", "SLERP follows the great arc at constant angular speed",
       "Right, the plane of q_A and q_B: SLERP's dots evenly spaced on the arc, NLERP's bunched at the ends; "
       "below, their angular speed",
       [](AppState& st) {
         interp(st, 0, true, true, 0.0);
         interpolation(st).arc_figure = true;
       }, 2.0, kFocusSpeedPlot},
      {"More keys: SQUAD vs piecewise SLERP", "interpolation", "More keys: SQUAD is smooth, piecewise SLERP kinks",
       "Blue, piecewise SLERP: a kink and a speed step at each key; orange, SQUAD: smooth",
       [](AppState& st) {
         InterpolationView& v = interpolation(st);
         v.chain_mode = true;
         v.apply_chain_preset(0);  // a loop through 5 keys
         v.playing = true;
       }, 6.0, kFocusChainPlot},
      {"Euler-angle interpolation", "interpolation", "Lerping Euler angles depends on the sequence and wraps badly",
       "Yaw 170° → −170°: Euler lerp (green) turns 340° the long way",
       [](AppState& st) { interp(st, 3, true, true, 0.0); }, 2.0},
      {"Numerical integration: drift", "integration", "First-order steps drift off the rotations",
       "Unnormalized, the matrix grows and shears and ‖q‖ drifts; the grey ghost is exact",
       [](AppState& st) {  // (all set: coming back from the next slide must undo its toggles)
         integration(st).apply_preset(st, 1);
         integration(st).race.normalize = integration(st).race.reorthonormalize = false;
         integration(st).steps_per_second = 50;
       }, 3.0},
      {"Numerical integration: Euler angles", "integration", "Euler-angle integration races near the singularity",
       "The path passes within 0.1° of gimbal lock: the Euler error jumps, the others stay small", [](AppState& st) {
         integration(st).apply_preset(st, 2);
         integration(st).race.normalize = integration(st).race.reorthonormalize = true;
         integration(st).steps_per_second = 40;
       }, 4.0},
      {"Comparisons of these representations", "comparison",
       "The criteria measured on this machine: storage, cost, interpolation, integration",
       "Counted operations and measured ns, as `orientlab compare`; shorter bars are better",
       [](AppState& st) {
         explore(st, Rep::Quaternion, kPose);
         static_cast<ComparisonView&>(*host(st).current()).table_in_view = true;
       }, 0.0},
  };
  return s;
}

void go_to_slide(AppState& st, int i) {
  ViewHost& h = host(st);
  const int n = static_cast<int>(slides().size());
  i = std::clamp(i, 0, n - 1);
  const Slide& s = slides()[static_cast<std::size_t>(i)];
  h.lecture.on = true;
  h.lecture.slide = i;
  h.lecture.opened_at = st.time;
  h.lecture.scroll_pending = true;
  select_view(st, s.view);
  s.setup(st);
  st.toast = {};  // "stored as …" from the setup: the caption says what the step is, and a toast would cover a label
}

void stop_lecture(AppState& st) { host(st).lecture.on = false; }

std::optional<scene::LectureStep> current_step(const AppState& st) {
  const ViewHost* h = host_if_any(st);
  if (!h || !h->lecture.on) return std::nullopt;
  // Frame k after the step opened has run its animation k + 1 times (the opening frame included).
  const double t = std::clamp(st.time - h->lecture.opened_at + st.dt, 0.0, 600.0);
  // (the drawer as the window shows it, and the enlarged tile: a screenshot replays as it was taken)
  return scene::LectureStep{h->lecture.slide + 1, std::round(t * 1e6) / 1e6, st.layout.drawer_width > 0, h->enlarged};
}

}  // namespace app::lecture
