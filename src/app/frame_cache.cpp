#include "app/frame_cache.hpp"

namespace app {
namespace {

bool same(const render::Camera& a, const render::Camera& b) {
  return a.yaw_deg == b.yaw_deg && a.pitch_deg == b.pitch_deg && a.distance == b.distance && a.fov_deg == b.fov_deg;
}

bool same(const render::GimbalRings& a, const render::GimbalRings& b) {
  return a.axes == b.axes && a.intrinsic == b.intrinsic && a.angles_rad == b.angles_rad && a.locked == b.locked;
}

bool same(const render::Trail& a, const render::Trail& b) {
  return a.color == b.color && a.points == b.points && a.width_px == b.width_px;
}

bool same(const render::Ghost& a, const render::Ghost& b) {
  return a.body == b.body && a.color == b.color && a.alpha == b.alpha;
}

template <class T>
bool same_list(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

}  // namespace

bool same_frame(const render::FrameDesc& a, const render::FrameDesc& b) {
  if (a.width != b.width || a.height != b.height || a.background != b.background || !same(a.camera, b.camera) ||
      a.body != b.body || a.mesh != b.mesh || a.grid != b.grid || a.world_axes != b.world_axes ||
      a.body_axes != b.body_axes || a.msaa_samples != b.msaa_samples || a.ui_scale != b.ui_scale)
    return false;
  if (a.gimbal.has_value() != b.gimbal.has_value() || (a.gimbal && !same(*a.gimbal, *b.gimbal))) return false;
  return same_list(a.trails, b.trails) && same_list(a.ghosts, b.ghosts);
}

}  // namespace app
