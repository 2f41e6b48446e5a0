#include "render/mesh_loader.hpp"

#include <tiny_obj_loader.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "render/embedded.hpp"
#include "sys/files.hpp"
#include "sys/text.hpp"

namespace render {
namespace {

constexpr glm::vec3 kDefaultColor(0.72f, 0.76f, 0.82f);  // a mesh with no colours: light steel grey

// The whole message escaped: file names and tokens from the file never reach the terminal as control codes.
[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw MeshError(sys::escaped(where + ": " + what));
}

// A token of the file as a message quotes it: only a short one (a number, a face corner), escaped, and never a
// whole line — the file may be another file's content, e.g. a planted "v API_KEY=..." line.
std::string quote_token(std::string_view token) {
  constexpr std::size_t kQuoted = 16;
  if (token.size() > kQuoted) return "(a token of " + std::to_string(token.size()) + " bytes)";
  std::string out(1, '\'');  // appended: GCC 12 warns wrongly (-Wrestrict) on "'" + std::string
  out += sys::escaped(token);
  out += '\'';
  return out;
}

// The whole token as a double, spelled as std::from_chars reads one. Emscripten's libc++ has no
// floating-point from_chars: there strtod reads a copy, refusing what from_chars would (a '+' sign,
// hexadecimal, leading space).
bool read_double(std::string_view token, double& value) {
#if defined(__cpp_lib_to_chars)
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
#else
  if (token.empty() || token[0] == '+' || std::isspace(static_cast<unsigned char>(token[0])) ||
      token.find_first_of("xX") != std::string_view::npos)
    return false;
  const std::string copy(token);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(copy.c_str(), &end);
  return errno != ERANGE && end == copy.c_str() + copy.size();
#endif
}

// Finite as a float (the mesh is stored in floats: 1e300 would become inf and draw nothing).
bool is_number(std::string_view token) {
  double value = 0.0;
  return read_double(token, value) && std::abs(value) <= double(std::numeric_limits<float>::max());
}

bool is_face_corner(std::string_view token) {  // v, v/t, v//n or v/t/n with non-zero integers
  int parts = 0;
  std::size_t start = 0;
  while (start <= token.size()) {
    const std::size_t slash = std::min(token.find('/', start), token.size());
    const std::string_view part = token.substr(start, slash - start);
    int value = 0;
    if (!part.empty()) {
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
      if (ec != std::errc() || end != part.data() + part.size() || value == 0) return false;
    } else if (parts == 0 || parts == 2) {
      return false;  // the position index is required, and v/t/ has nothing after the last slash
    }
    ++parts;
    start = slash + 1;
  }
  return parts <= 3;
}

// tinyobjloader silently reads "v 1 x 2" as (1, 0, 2) and skips bad faces: check the lines it
// would accept, so a broken file is an error that says where instead of a broken picture.
void validate_obj(std::string_view text, const std::string& name) {
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string_view> tokens;
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    if (tokens.empty()) continue;
    const std::string where = name + ":" + std::to_string(line_no);
    const std::string_view key = tokens[0];
    const std::size_t args = tokens.size() - 1;
    if (key == "v" || key == "vn" || key == "vt") {
      const std::size_t need = key == "vt" ? 1 : 3;
      if (args < need || args > 7)
        fail(where, quote_token(key) + " needs " + std::to_string(need) + " numbers, got " + std::to_string(args));
      for (std::size_t k = 1; k < tokens.size(); ++k)
        if (!is_number(tokens[k])) fail(where, "not a number within a float's range: " + quote_token(tokens[k]));
    } else if (key == "f") {
      if (args < 3) fail(where, "a face needs at least 3 corners, got " + std::to_string(args));
      for (std::size_t k = 1; k < tokens.size(); ++k)
        if (!is_face_corner(tokens[k])) fail(where, "bad face corner " + quote_token(tokens[k]));
    }
  }
}

struct CornerKey {
  int vertex, normal, material;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint64_t h = static_cast<std::uint32_t>(k.vertex);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.normal);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.material);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

MeshData build_mesh(const std::string& obj_text, tinyobj::MaterialReader& materials_reader, const std::string& name) {
  validate_obj(obj_text, name);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(obj_text);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &materials_reader, true, false))
    fail(name, err.empty() ? "cannot parse" : sys::short_token(err, 80));
  if (!err.empty() && err.find("not found") == std::string::npos)  // missing .mtl: grey, not fatal
    fail(name, sys::short_token(err, 80));
  const std::size_t n_positions = attrib.vertices.size() / 3, n_normals = attrib.normals.size() / 3;
  const bool vertex_colors = attrib.colors.size() == attrib.vertices.size() && !attrib.colors.empty();

  MeshData mesh;
  mesh.name = name;
  bool missing_normals = false;
  std::unordered_map<CornerKey, std::uint32_t, CornerHash> corner_ids;
  for (const tinyobj::shape_t& shape : shapes) {
    const std::size_t n_corners = shape.mesh.indices.size();
    corner_ids.reserve(corner_ids.size() + n_corners);
    mesh.indices.reserve(mesh.indices.size() + n_corners);
    for (std::size_t c = 0; c < n_corners; ++c) {
      const tinyobj::index_t idx = shape.mesh.indices[c];
      const int material = shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[c / 3];
      if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= n_positions)
        fail(name, "face in '" + shape.name + "' uses vertex " + std::to_string(idx.vertex_index + 1) +
                       " but the file has " + std::to_string(n_positions));
      if (idx.normal_index >= 0 && static_cast<std::size_t>(idx.normal_index) >= n_normals)
        fail(name, "face in '" + shape.name + "' uses normal " + std::to_string(idx.normal_index + 1) +
                       " but the file has " + std::to_string(n_normals));
      // Without a normal, corners at one position share one vertex so smooth normals can be computed.
      const CornerKey key{idx.vertex_index, idx.normal_index, material};
      const auto [it, inserted] = corner_ids.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
      if (inserted) {
        const float* p = &attrib.vertices[3 * static_cast<std::size_t>(idx.vertex_index)];
        Vertex v{{p[0], p[1], p[2]}, {0.0f, 0.0f, 0.0f}, kDefaultColor};
        if (idx.normal_index >= 0) {
          const float* n = &attrib.normals[3 * static_cast<std::size_t>(idx.normal_index)];
          const glm::vec3 normal(n[0], n[1], n[2]);
          if (glm::length(normal) > 0.0f) v.normal = glm::normalize(normal); else missing_normals = true;
        } else {
          missing_normals = true;
        }
        if (material >= 0 && static_cast<std::size_t>(material) < materials.size()) {
          const auto& kd = materials[static_cast<std::size_t>(material)].diffuse;
          v.color = {kd[0], kd[1], kd[2]};
        } else if (vertex_colors) {
          const float* col = &attrib.colors[3 * static_cast<std::size_t>(idx.vertex_index)];
          v.color = {col[0], col[1], col[2]};
        }
        mesh.vertices.push_back(v);
      }
      mesh.indices.push_back(it->second);
    }
  }
  if (mesh.indices.empty()) fail(name, "no faces (an OBJ mesh needs 'f' lines)");
  if (mesh.vertices.size() > 0xFFFFFFFFull) fail(name, "too many vertices");
  fit_unit_sphere(mesh);  // first: normals of huge (float-range) coordinates would overflow
  if (missing_normals) compute_vertex_normals(mesh);
  for (const Vertex& v : mesh.vertices)
    if (!std::isfinite(v.position.x + v.position.y + v.position.z + v.normal.x + v.normal.y + v.normal.z))
      fail(name, "coordinates that cannot be drawn (not finite once fit to the unit sphere)");
  return mesh;
}

// A relative path with no ".." part: it cannot leave the folder it is resolved in.
bool stays_below(const std::filesystem::path& p) {
  if (p.empty() || p.is_absolute() || p.has_root_directory()) return false;
  for (const auto& part : p)
    if (part == "..") return false;
  return true;
}

// `mtllib` only from the OBJ's own folder or below: an OBJ (perhaps named by a shared PNG's scene) must not
// read files elsewhere. A missing library leaves the mesh grey, as tinyobjloader's own reader does.
class FolderMaterialReader : public tinyobj::MaterialReader {
 public:
  FolderMaterialReader(std::filesystem::path dir, std::string obj_name)
      : dir_(std::move(dir)), obj_name_(std::move(obj_name)) {}
  bool operator()(const std::string& mat_id, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* mat_map, std::string* warn, std::string* err) override {
    if (!stays_below(mat_id))
      fail(obj_name_, "mtllib " + quote_token(mat_id) + " is outside the OBJ's folder (materials are read only from "
                      "its folder or below)");
    const std::filesystem::path file = dir_ / mat_id;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      if (err != nullptr) *err += "Material file not found\n";
      return false;
    }
    std::string text;
    try {
      text = sys::read_regular_file(file, kMaxMeshFileBytes, "a material library");
    } catch (const sys::FileError& e) {
      throw MeshError(e.what());
    }
    std::istringstream in(text);
    tinyobj::LoadMtl(mat_map, materials, &in, warn, err);
    return true;
  }

 private:
  std::filesystem::path dir_;
  std::string obj_name_;
};

}  // namespace

MeshData load_obj(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::string text;
  try {
    text = sys::read_regular_file(file, kMaxMeshFileBytes, "a mesh file");
  } catch (const sys::FileError& e) {
    throw MeshError(e.what());
  }
  FolderMaterialReader materials(file.has_parent_path() ? file.parent_path() : std::filesystem::path("."), name);
  return build_mesh(text, materials, name);
}

MeshData parse_obj(const std::string& obj_text, const std::string& mtl_text, const std::string& name) {
  std::istringstream mtl(mtl_text);
  tinyobj::MaterialStreamReader materials(mtl);
  return build_mesh(obj_text, materials, name);
}

const MeshData& builtin_airplane() {
  static const MeshData mesh = [] {
    const auto files = embedded::asset_files();
    MeshData m = parse_obj(std::string(find_embedded(files, "airplane.obj")),
                           std::string(find_embedded(files, "airplane.mtl")), "airplane.obj (built in)");
    m.name = "airplane";
    return m;
  }();
  return mesh;
}

}  // namespace render
