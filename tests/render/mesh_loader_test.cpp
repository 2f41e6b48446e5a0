// OBJ loading: good files, missing and malformed ones, meshes without normals, a huge mesh.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>
#include <cmath>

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
  const pixels::Rgba8Image image = o.render(f);
  const auto drawn = render_test::find_pixels(image, [](glm::vec3 c) { return c != glm::vec3(1.0f); });
  EXPECT_GT(drawn.count, 128 * 128 / 10) << "the mesh covers part of the picture";
}

namespace {

std::string load_error(const fs::path& p) {
  try {
    render::load_obj(p);
  } catch (const render::MeshError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshLoaderHostile, OnlyRegularFilesWithinTheLimitAreRead) {
  EXPECT_NE(load_error("/dev/zero").find("/dev/zero: is a character device, not a regular file (a mesh file)"),
            std::string::npos)
      << load_error("/dev/zero");
  const fs::path fifo = scratch_dir() / "fifo.obj";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);  // nobody writes: a blocking read would hang (ctest's timeout)
  EXPECT_NE(load_error(fifo).find("is a FIFO"), std::string::npos) << load_error(fifo);
  EXPECT_NE(load_error(scratch_dir()).find("is a directory"), std::string::npos);
}

TEST(MeshLoaderHostile, MessagesQuoteNoLinesAndNoLongTokens) {
  const std::string planted = load_error(write_file("planted.obj", "v API_KEY=sk-0123456789abcdef 0 0\nf 1 1 1\n"));
  EXPECT_EQ(planted.find("sk-0123"), std::string::npos) << planted;
  EXPECT_NE(planted.find("planted.obj:1: not a number within a float's range: (a token of 27 bytes)"),
            std::string::npos)
      << planted;
  const std::string short_line = load_error(write_file("short.obj", "v 1 2\n"));
  EXPECT_NE(short_line.find("short.obj:1: 'v' needs 3 numbers, got 2"), std::string::npos) << short_line;
  const std::string esc = load_error(write_file("esc.obj", "v 1 2 \x1b[2J\n"));
  EXPECT_EQ(esc.find('\x1b'), std::string::npos) << esc;
  EXPECT_NE(esc.find("'\\x1b[2J'"), std::string::npos) << esc;
}

TEST(MeshLoaderHostile, MaterialsOnlyFromTheObjsFolder) {
  const fs::path dir = scratch_dir() / "mtl";
  fs::create_directories(dir / "sub");
  std::ofstream(scratch_dir() / "secret.mtl") << "newmtl red\nKd 1 0 0\n";
  std::ofstream(dir / "sub" / "ok.mtl") << "newmtl red\nKd 1 0 0\n";
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  std::ofstream(dir / "up.obj") << "mtllib ../secret.mtl\n" << tri;
  std::ofstream(dir / "abs.obj") << "mtllib " << (scratch_dir() / "secret.mtl").string() << "\n" << tri;
  std::ofstream(dir / "below.obj") << "mtllib sub/ok.mtl\n" << tri;
  EXPECT_NE(load_error(dir / "up.obj").find("mtllib '../secret.mtl' is outside the OBJ's folder"), std::string::npos)
      << load_error(dir / "up.obj");
  EXPECT_NE(load_error(dir / "abs.obj").find("is outside the OBJ's folder"), std::string::npos);
  const render::MeshData below = render::load_obj(dir / "below.obj");
  ASSERT_FALSE(below.vertices.empty());
  EXPECT_FLOAT_EQ(below.vertices[0].color.r, 1.0f);  // its material was read
}

TEST(MeshLoaderHostile, CoordinatesBeyondAFloatAreRefused) {
  // 1e300 is a double but inf as a float: the mesh would be drawn as nothing.
  const std::string e = load_error(write_file("huge.obj", "v 1e300 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_NE(e.find("huge.obj:1: not a number within a float's range: '1e300'"), std::string::npos) << e;
  // Large but finite floats are fit to the unit sphere and drawn.
  const render::MeshData big = render::load_obj(write_file("big.obj", "v 3e38 0 0\nv -3e38 0 0\nv 0 3e38 0\nf 1 2 3\n"));
  for (const auto& v : big.vertices) EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.normal.z));
}

}  // namespace
