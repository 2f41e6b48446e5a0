#pragma once
// "The rotation taking v to w" (slide "Axis-Angle Representation"):
//   r = v × w,  θ = arccos(v · w)
// Both v and w are draggable: press near a tip (or pick "drag moves v / w" in the panel) and that
// tip follows the cursor over the sphere the tips lie on; r and θ are drawn, the numbers follow
// live, and the airplane is turned by (r, θ). The app's orientation is kept equal to that
// rotation, so w = R v; turning R any other way (a slide, R reset) moves w with it.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "app/lecture/view.hpp"
#include "orient/types.hpp"
#include "render/frame.hpp"

namespace app::lecture {

// The renderer's projection of one frame (render/view.cpp make_view: orbit camera, lookAt the
// origin with +z up, perspective), for picking and dragging in it. Pixels: framebuffer, y down.
struct ViewProjection {
  render::Camera camera;
  int width = 1, height = 1;

  glm::dvec2 project(const glm::dvec3& p) const;
  // The point of the sphere |p| = radius under pixel px: where the eye ray meets it on the front
  // (or, with back = true, the far side); if the ray misses, the silhouette point in the
  // cursor's direction (so a tip dragged past the rim stays on the rim, under the cursor's bearing).
  glm::dvec3 on_sphere(glm::dvec2 px, double radius, bool back = false) const;
  glm::dvec3 eye() const;
};

// The view's model: the two unit vectors and what a drag does to them.
struct VToW {
  static constexpr double kTip = 1.35;  // the tips' sphere (outside the airplane)
  // The defaults, chosen for the default camera (yaw −60°, pitch 20°): v and w both lean up and
  // towards the viewer, left and right of the airplane (so neither hides behind it, nor lies along
  // one of its axes as v = x did), θ = 100° apart, and r = v × w tilts ~40° towards the viewer,
  // so both the purple axis and the arc from v to w read. v ⟂ r, so the arc is the widest one.
  static glm::dvec3 default_v();
  static glm::dvec3 default_w();
  glm::dvec3 v = default_v(), w = default_w();  // unit

  orient::AxisAngle<double> rotation() const;  // (r, θ) taking v to w (orient::rotation_between)
  // 0: v, 1: w — the one whose drawn tip is nearer pixel px.
  int pick(const ViewProjection& vp, glm::dvec2 px) const;
  // Moves vector `which` (0 v, 1 w) so its tip lies under px, on the side of the sphere it is on.
  void drag(int which, const ViewProjection& vp, glm::dvec2 px);
  void set(int which, const glm::dvec3& u);  // normalized; ignored if ~zero
};

// The default rotation (r, θ) taking default_v to default_w, as a quaternion: slide 7's orientation.
orient::Quat<double> default_v_to_w();

enum class DragTarget { NearestTip = 0, V = 1, W = 2 };

class RotationBetweenView : public View {
 public:
  const char* id() const override { return "v-to-w"; }
  const char* title() const override { return "Rotation taking v to w"; }
  void enter(AppState& st) override;
  bool set_up(AppState& st, const ViewSetup& s) override;
  void update(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  bool tiled() const override { return false; }
  std::vector<std::string> mouse_hints() const override;
  void state(nlohmann::json& out) const override;

  // The single tile's projection (the whole 3D view) and the cursor in its pixels.
  ViewProjection projection(const AppState& st) const;

  VToW m;
  DragTarget drag_target = DragTarget::NearestTip;
  int dragging() const { return dragging_; }  // -1 none, 0 v, 1 w

 private:
  void sync_rotation(AppState& st);  // the app's orientation ← (r, θ)

  int dragging_ = -1;
  bool back_ = false;  // the dragged tip is on the far side of the sphere
  orient::Quat<double> synced_{1, 0, 0, 0};  // the orientation this view last set
  glm::dvec2 tip_window_px_[2]{};            // where v's and w's tips are drawn, window coordinates
};

}  // namespace app::lecture
