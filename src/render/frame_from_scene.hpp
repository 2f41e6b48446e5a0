#pragma once
// Scene state → render::FrameDesc: the one mapping the offscreen front end (`orientlab render`, `golden`, tests)
// and the window share, so a screenshot can always be re-rendered. Lives in the render layer because render may
// know the scene layer; the scene layer (scene/resolve.hpp) does all the mathematics and knows no GL.
#include <optional>

#include "render/frame.hpp"
#include "render/mesh_data.hpp"
#include "scene/resolve.hpp"
#include "scene/scene.hpp"

namespace render {

// `mesh` is the GPU mesh of scene.mesh (nullptr: the built-in airplane). Throws what scene::resolve throws.
FrameDesc frame_from_scene(const scene::Scene& s, const Mesh* mesh = nullptr);
FrameDesc frame_from_scene(const scene::Scene& s, const scene::Resolved& resolved, const Mesh* mesh);

// The OBJ named by scene.mesh, or nullopt for the built-in airplane. Throws render::MeshError.
std::optional<MeshData> load_scene_mesh(const scene::Scene& s);

// Gimbal lock as the rings show it: the middle angle within 1° (in radians) of its singular value.
// One threshold for the window and the offscreen renders, so a screenshot re-rendered from its PNG
// (`render --from-png`) highlights exactly what the window did. A display threshold, not the
// calculator's 1e-7 rad lock rule: within 1° the outer and inner rings already look coplanar.
inline constexpr double kRingsLockedWithinDeg = 1.0;
inline constexpr double kRingsLockedWithin = kRingsLockedWithinDeg * 3.14159265358979323846 / 180.0;

}  // namespace render
