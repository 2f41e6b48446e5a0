// The OBJ loader on any text (and a material library: the input's bytes after the first NUL):
// a MeshError naming the problem, or a mesh whose every index names one of its vertices and whose
// triangles come in threes — what the GPU upload (render/mesh.cpp) relies on.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "render/mesh_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string obj(all.substr(0, nul));
  const std::string mtl(nul == std::string_view::npos ? std::string_view() : all.substr(nul + 1));
  render::MeshData mesh;
  try {
    mesh = render::parse_obj(obj, mtl, "fuzz.obj");
  } catch (const render::MeshError& e) {
    fuzz::check(std::string_view(e.what()).starts_with("fuzz.obj"), std::string("the message names no file: ") + e.what());
    return 0;
  }
  fuzz::check(mesh.indices.size() % 3 == 0, "indices not in threes");
  for (const std::uint32_t i : mesh.indices)
    fuzz::check(i < mesh.vertices.size(), "index " + std::to_string(i) + " past the vertices");
  return 0;
}
