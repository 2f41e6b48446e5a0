#include "render/frame_from_scene.hpp"

#include "orient/gimbal.hpp"
#include "render/mesh_loader.hpp"

namespace render {
namespace {

// Trails in a few distinct colours that read on the light background (and for colour-blind viewers: magenta,
// teal, orange, violet).
constexpr glm::vec4 kTrailColours[] = {
    {0.85f, 0.25f, 0.55f, 1.0f}, {0.10f, 0.60f, 0.60f, 1.0f}, {0.90f, 0.55f, 0.10f, 1.0f}, {0.45f, 0.30f, 0.80f, 1.0f}};

glm::dmat3 to_glm(const orient::Mat3<double>& m) { return glm::dmat3(m); }

GimbalRings rings_of(const scene::GimbalState& g) {
  GimbalRings r;
  for (int i = 0; i < 3; ++i) {
    r.axes[std::size_t(i)] = static_cast<int>(g.sequence.axes[std::size_t(i)]);
    r.angles_rad[std::size_t(i)] = g.angles[i];
  }
  r.intrinsic = g.sequence.intrinsic;
  r.locked = orient::gimbal_distance(orient::Euler<double>{g.sequence, g.angles}) < kRingsLockedWithin;
  return r;
}

}  // namespace

FrameDesc frame_from_scene(const scene::Scene& s, const scene::Resolved& resolved, const Mesh* mesh) {
  FrameDesc f;
  f.width = s.width;
  f.height = s.height;
  f.background = glm::vec4(float(s.background[0]), float(s.background[1]), float(s.background[2]), 1.0f);
  f.camera = Camera{s.camera.yaw, s.camera.pitch, s.camera.distance, s.camera.fov};
  f.body = to_glm(resolved.body);
  f.mesh = mesh;
  f.grid = s.overlays.grid;
  f.world_axes = s.overlays.world_axes;
  f.body_axes = s.overlays.body_axes;
  if (resolved.gimbal) f.gimbal = rings_of(*resolved.gimbal);
  for (std::size_t i = 0; i < resolved.trails.size(); ++i) {
    Trail t;
    t.color = kTrailColours[i % std::size(kTrailColours)];
    for (const auto& p : resolved.trails[i]) t.points.emplace_back(p[0], p[1], p[2]);
    f.trails.push_back(std::move(t));
  }
  for (const auto& g : resolved.ghosts) {
    Ghost ghost;
    ghost.body = to_glm(g);
    ghost.alpha = float(s.ghosts.opacity);
    f.ghosts.push_back(ghost);
  }
  f.msaa_samples = s.msaa;
  f.ui_scale = static_cast<float>(s.line_scale);
  return f;
}

FrameDesc frame_from_scene(const scene::Scene& s, const Mesh* mesh) {
  return frame_from_scene(s, scene::resolve(s), mesh);
}

std::optional<MeshData> load_scene_mesh(const scene::Scene& s) {
  if (s.mesh == scene::kBuiltinAirplane) return std::nullopt;
  return load_obj(s.mesh);
}

}  // namespace render
