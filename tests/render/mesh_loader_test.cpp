// OBJ loading: good files, missing and malformed ones, meshes without normals, a huge mesh.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/mesh.hpp"
#include "render/mesh_loader.hpp"
#include "render_test_util.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() / ("orientlab_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch_dir() / name;
  std::ofstream(p) << text;
  return p;
}

const char* kCube =
    "mtllib cube.mtl\n"
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "usemtl red\n"
    "f 1 4 3 2\nf 5 6 7 8\n"
    "usemtl blue\n"
    "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const render::MeshError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(MeshLoader, CubeWithMaterialsWithoutNormals) {
  write_file("cube.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  const render::MeshData m = render::load_obj(write_file("cube.obj", kCube));
  EXPECT_EQ(m.triangle_count(), 12u);
  int red = 0, blue = 0;
  double farthest = 0.0;
  for (const render::Vertex& v : m.vertices) {
    red += v.color == glm::vec3(1, 0, 0);
    blue += v.color == glm::vec3(0, 0, 1);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(v.normal, v.position), 0.0f) << "computed normals point outwards";
    farthest = std::max(farthest, static_cast<double>(glm::length(v.position)));
  }
  EXPECT_GT(red, 0);
  EXPECT_GT(blue, 0);
  EXPECT_NEAR(farthest, 1.0, 1e-6) << "scaled to the unit sphere";
}

TEST(MeshLoader, KeepsGivenNormalsAndCentres) {
  const render::MeshData m = render::parse_obj(
      "v 10 10 10\nv 12 10 10\nv 10 12 10\nvn 0 0 5\nf 1//1 2//1 3//1\n", "", "tri.obj");
  ASSERT_EQ(m.vertices.size(), 3u);
  glm::vec3 centre(0.0f);
  for (const render::Vertex& v : m.vertices) {
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    centre += v.position / 3.0f;
  }
  EXPECT_NEAR(glm::length(centre), 0.0f, 1e-5f);
}

TEST(MeshLoader, VertexColours) {
  const render::MeshData m =
      render::parse_obj("v 0 0 0 0 1 0\nv 1 0 0 0 1 0\nv 0 1 0 0 1 0\nf 1 2 3\n", "", "vc.obj");
  for (const render::Vertex& v : m.vertices) EXPECT_EQ(v.color, glm::vec3(0, 1, 0));
}

TEST(MeshLoader, MissingFileIsAnErrorNamingIt) {
  const std::string m = message_of([] { render::load_obj("/nonexistent/dir/plane.obj"); });
  EXPECT_NE(m.find("/nonexistent/dir/plane.obj"), std::string::npos) << m;
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
}

TEST(MeshLoader, MalformedLinesAreErrorsWithFileAndLine) {
  const fs::path bad = write_file("bad.obj", "# a comment\nv 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n");
  const std::string m = message_of([&] { render::load_obj(bad); });
  EXPECT_NE(m.find(bad.string() + ":3:"), std::string::npos) << m;
  EXPECT_NE(m.find("'x'"), std::string::npos) << m;

  EXPECT_NE(message_of([] { render::parse_obj("v 0 0 0\nv 1 0 0\nf 1 2\n", "", "two.obj"); }).find("two.obj:3:"),
            std::string::npos);
  EXPECT_NE(message_of([] { render::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "", "range.obj"); })
                .find("range.obj"),
            std::string::npos);
  EXPECT_NE(message_of([] { render::parse_obj("v 0 0 0\nf 1 a 2\n", "", "corner.obj"); }).find("corner.obj:2:"),
            std::string::npos);
  EXPECT_NE(message_of([] { render::parse_obj("# nothing\n", "", "empty.obj"); }).find("no faces"),
            std::string::npos);
}

TEST(MeshLoader, BuiltinAirplaneHasItsParts) {
  const render::MeshData& a = render::builtin_airplane();
  EXPECT_GT(a.triangle_count(), 200u);
  // The nose (orange) is the vertex farthest along +x; the fin (gold) the one farthest along +z.
  const render::Vertex* nose = &a.vertices[0];
  const render::Vertex* top = &a.vertices[0];
  for (const render::Vertex& v : a.vertices) {
    if (v.position.x > nose->position.x) nose = &v;
    if (v.position.z > top->position.z) top = &v;
  }
  EXPECT_TRUE(render_test::is_nose_orange(nose->color));
  EXPECT_GT(top->color.r, 0.8f);
  EXPECT_GT(top->color.g, 0.6f);
  EXPECT_LT(top->color.b, 0.3f);
  EXPECT_LT(top->position.x, 0.0f) << "the fin is at the tail";
}

TEST(MeshLoader, MillionTrianglesLoadAndRender) {
  // A 709 × 709 height field: 1,002,528 triangles, generated as OBJ text.
  constexpr int n = 709;
  std::string text;
  text.reserve(40u << 20);
  char line[96];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int len = std::snprintf(line, sizeof line, "v %d %d %d\n", i, j, (i * j) % 7);
      text.append(line, static_cast<std::size_t>(len));
    }
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j + 1, b = a + 1, c = a + n, d = c + 1;
      const int len = std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", a, c, b, b, c, d);
      text.append(line, static_cast<std::size_t>(len));
    }
  const render::MeshData m = render::parse_obj(text, "", "huge.obj");
  EXPECT_GE(m.triangle_count(), 1'000'000u);
  EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>(n) * n);

  auto& o = render_test::offscreen();
  const render::Mesh& gpu = o.upload(m);
  EXPECT_EQ(gpu.triangle_count(), m.triangle_count());
  render::FrameDesc f;
  f.width = f.height = 128;
  f.mesh = &gpu;
  f.camera.pitch_deg = 60.0;  // it is nearly flat: look from above
  f.grid = f.world_axes = f.body_axes = false;
  f.background = {1, 1, 1, 1};
  const render::Image image = o.render(f);
  const auto drawn = render_test::find_pixels(image, [](glm::vec3 c) { return c != glm::vec3(1.0f); });
  EXPECT_GT(drawn.count, 128 * 128 / 10) << "the mesh covers part of the picture";
}
