// Generated meshes for the overlays, in their own unit frames (white; tinted when drawn).
#pragma once

#include "render/mesh_data.hpp"

namespace render::shapes {

// Torus around the z axis: centre-line radius 1, tube radius `tube`.
MeshData torus(float tube, int segments = 96, int sides = 12);
// Closed cylinder of radius 1 from z = 0 to z = 1.
MeshData cylinder(int sides = 16);
// Closed cone with base radius 1 at z = 0 and apex at z = 1.
MeshData cone(int sides = 20);
// Unit sphere (UV sphere).
MeshData sphere(int rings = 12, int segments = 20);

}  // namespace render::shapes
