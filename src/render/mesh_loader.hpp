// OBJ meshes through tinyobjloader, and the built-in airplane (assets/airplane.obj, embedded).
// Colours come from the material's diffuse Kd, else from vertex colours ("v x y z r g b"), else a
// neutral grey; normals are computed when the file has none; the result is fit to the unit sphere.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/mesh_data.hpp"

namespace render {

// A file that cannot be read or parsed; the message starts with the file name (and ":LINE" when
// the problem is on one line), e.g. "bad.obj:12: 'v' needs 3 numbers, got 'v 1 x 2'".
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The largest OBJ (and .mtl) file read: 64 MiB.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(64) << 20;

// Reads a regular file of at most kMaxMeshFileBytes; its `mtllib` files only from its own folder or below.
// Messages quote at most a short, escaped token of the file, never a line.
MeshData load_obj(const std::filesystem::path& file);

// Parses OBJ text (and the text of its one material library, may be empty); `name` is used in
// error messages in place of a file name.
MeshData parse_obj(const std::string& obj_text, const std::string& mtl_text, const std::string& name);

// The built-in airplane (body axes: x = nose, y = left wing, z = up). Parsed once, then cached.
const MeshData& builtin_airplane();

}  // namespace render
