// RAII GL objects, shader error messages, MSAA clamping, the two offscreen backends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "render/embedded.hpp"
#include "render/gl_types.hpp"
#include "render/renderer.hpp"
#include "render/shader.hpp"
#include "render_test_util.hpp"

using render_test::offscreen;
using render_test::read_rect;

TEST(GlTypes, CreateOwnMoveAndDelete) {
  offscreen();
  GLuint id = 0;
  {
    render::Buffer a;
    id = a.id();
    ASSERT_NE(id, 0u);
    glBindBuffer(GL_ARRAY_BUFFER, id);  // a name becomes a buffer object when first bound
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_TRUE(glIsBuffer(id));
    render::Buffer b = std::move(a);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty by contract
    EXPECT_FALSE(a);
    EXPECT_EQ(b.id(), id);
    render::Buffer c;
    c = std::move(b);
    EXPECT_EQ(c.id(), id);
    EXPECT_TRUE(glIsBuffer(id));
  }
  EXPECT_FALSE(glIsBuffer(id));  // the last owner deleted it
}

TEST(GlTypes, EveryKindDeletesItsObject) {
  offscreen();
  GLuint tex = 0, vao = 0, fbo = 0, rbo = 0;
  {
    render::Texture t;
    render::VertexArray v;
    render::Framebuffer f;
    render::Renderbuffer r;
    glBindTexture(GL_TEXTURE_2D, t.id());
    glBindVertexArray(v.id());
    glBindFramebuffer(GL_FRAMEBUFFER, f.id());
    glBindRenderbuffer(GL_RENDERBUFFER, r.id());
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    tex = t.id(), vao = v.id(), fbo = f.id(), rbo = r.id();
    EXPECT_TRUE(glIsTexture(tex) && glIsVertexArray(vao) && glIsFramebuffer(fbo) && glIsRenderbuffer(rbo));
  }
  EXPECT_FALSE(glIsTexture(tex));
  EXPECT_FALSE(glIsVertexArray(vao));
  EXPECT_FALSE(glIsFramebuffer(fbo));
  EXPECT_FALSE(glIsRenderbuffer(rbo));
}

TEST(Shader, CompileErrorNamesTheFileAndCarriesTheLog) {
  offscreen();
  const render::ShaderSource broken{GL_FRAGMENT_SHADER, "broken.frag.glsl",
                                    "out vec4 c;\nvoid main() { c = vec4(undeclared); }\n"};
  try {
    render::Program p({render::embedded_shader("mesh.vert.glsl"), broken});
    FAIL() << "a broken shader compiled";
  } catch (const render::ShaderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("broken.frag.glsl"), std::string::npos) << message;
    EXPECT_NE(message.find("undeclared"), std::string::npos) << message;  // the driver's log
    EXPECT_NE(message.find("0:2("), std::string::npos) << message;  // the file's line, not the header's
  }
}

TEST(Shader, LinkErrorNamesTheFiles) {
  offscreen();
  const render::ShaderSource vs{GL_VERTEX_SHADER, "a.vert.glsl",
                                "out vec3 v_only_here;\nvoid main() { v_only_here = vec3(1); "
                                "gl_Position = vec4(0); }\n"};
  const render::ShaderSource fs{GL_FRAGMENT_SHADER, "b.frag.glsl",
                                "out vec4 c;\nvoid not_main() { c = vec4(1); }\n"};
  try {
    render::Program p({vs, fs});
    FAIL() << "mismatched shaders linked";
  } catch (const render::ShaderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("a.vert.glsl"), std::string::npos) << message;
    EXPECT_NE(message.find("b.frag.glsl"), std::string::npos) << message;
    EXPECT_NE(message.find("link"), std::string::npos) << message;
  }
}

TEST(Shader, EmbeddedShadersAreNamedByTheirSourceFile) {
  EXPECT_EQ(render::embedded_shader("mesh.frag.glsl").name, "shaders/mesh.frag.glsl");
  EXPECT_EQ(render::embedded_shader("line.vert.glsl").stage, static_cast<GLenum>(GL_VERTEX_SHADER));
  EXPECT_EQ(render::embedded_shader("line.frag.glsl").stage, static_cast<GLenum>(GL_FRAGMENT_SHADER));
  EXPECT_THROW(render::embedded_shader("line.geom.glsl"), render::ShaderError);  // no geometry stage: WebGL2 lacks it
}

// Every file in shaders/ is embedded, compiles on its own, and links into the renderer's programs.
TEST(Shader, EmbeddedShadersAllCompile) {
  offscreen();
  std::set<std::string> on_disk, embedded;
  for (const auto& e : std::filesystem::directory_iterator(ORIENTLAB_SHADER_DIR))
    if (e.path().extension() == ".glsl") on_disk.insert(e.path().filename().string());
  for (const render::EmbeddedFile& f : render::embedded::shader_files()) embedded.emplace(f.name);
  ASSERT_EQ(embedded, on_disk) << "every shader in shaders/ is embedded, and nothing else";
  ASSERT_GE(embedded.size(), 5u);
  for (const std::string& name : embedded)
    EXPECT_NO_THROW(render::Shader{render::embedded_shader(name)}) << name;
  // The programs the renderer links (renderer.cpp): mesh, depth-only, and the thick lines.
  using render::embedded_shader;
  EXPECT_NO_THROW(render::Program({embedded_shader("mesh.vert.glsl"), embedded_shader("mesh.frag.glsl")}));
  EXPECT_NO_THROW(render::Program({embedded_shader("mesh.vert.glsl"), embedded_shader("depth.frag.glsl")}));
  EXPECT_NO_THROW(render::Program({embedded_shader("line.vert.glsl"), embedded_shader("line.frag.glsl")}));
  EXPECT_THROW(render::embedded_shader("no-such.frag.glsl"), std::runtime_error);
}

TEST(Msaa, SamplesAreClampedToTheContextMaximum) {
  auto& o = offscreen();
  render::FrameDesc f;
  f.width = 64;
  f.height = 48;
  f.msaa_samples = 1000;
  const pixels::Rgba8Image image = o.render(f);
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  EXPECT_GE(o.renderer().max_samples(), 4);
  EXPECT_EQ(o.renderer().samples(), o.renderer().max_samples());
  f.msaa_samples = 4;
  o.render(f);
  EXPECT_EQ(o.renderer().samples(), 4);
  f.msaa_samples = 1;
  o.render(f);
  EXPECT_EQ(o.renderer().samples(), 0);
}

TEST(Msaa, AntiAliasingSoftensEdges) {
  // With MSAA a silhouette has in-between colours; without, every pixel is one of few values.
  auto& o = offscreen();
  render::FrameDesc f;
  f.width = f.height = 128;
  f.grid = f.world_axes = f.body_axes = false;
  f.background = {1, 1, 1, 1};
  const auto count_grays = [](const pixels::Rgba8Image& im) {
    std::set<int> levels;
    for (std::size_t i = 0; i < im.rgba.size(); i += 4) levels.insert(im.rgba[i] * 65536 + im.rgba[i + 1] * 256 + im.rgba[i + 2]);
    return levels.size();
  };
  f.msaa_samples = 0;
  const std::size_t aliased = count_grays(o.render(f));
  f.msaa_samples = 4;
  const std::size_t smooth = count_grays(o.render(f));
  EXPECT_GT(smooth, aliased);
}

TEST(Backends, OsmesaAndEglGiveIdenticalImages) {
  render::FrameDesc f;
  f.width = 200;
  f.height = 150;
  f.body = glm::dmat3(0.8, 0.5, 0.1, -0.5, 0.8, 0.2, 0.0, -0.2, 1.0);
  f.gimbal = render::GimbalRings{{2, 0, 2}, false, {0.3, 0.9, -0.4}, false};
  f.ghosts.push_back(render::Ghost{});
  f.trails.push_back(render::Trail{{0.2f, 0.4f, 0.9f, 1.0f}, {{1, 0, 0}, {0.7, 0.7, 0}, {0, 1, 0.2}}, 5.0f});
  const pixels::Rgba8Image a = offscreen(platform::Backend::osmesa).render(f);
  const pixels::Rgba8Image b = offscreen(platform::Backend::egl).render(f);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_TRUE(a.rgba == b.rgba);
  // And rendering is deterministic run to run.
  EXPECT_TRUE(offscreen(platform::Backend::osmesa).render(f).rgba == a.rgba);
}

TEST(Backends, NamesParse) {
  EXPECT_EQ(platform::parse_backend("osmesa"), platform::Backend::osmesa);
  EXPECT_EQ(platform::parse_backend("egl"), platform::Backend::egl);
  EXPECT_EQ(platform::backend_name(platform::Backend::egl), "egl");
  EXPECT_THROW(platform::parse_backend("vulkan"), std::invalid_argument);
}

TEST(Readback, IntoAReusedImageEqualsAFreshOne) {
  // read_rgba(Image&) flips rows in place in the caller's buffer: whatever size that buffer had,
  // the result is the fresh readback, pixel for pixel (odd and even heights: the middle row stays).
  auto& o = offscreen();
  render::FrameDesc f;
  pixels::Rgba8Image reused;
  for (const auto& [w, h] : {std::pair{96, 64}, std::pair{40, 33}, std::pair{120, 90}}) {
    f.width = w;
    f.height = h;
    f.body = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
    const pixels::Rgba8Image fresh = o.render(f);
    o.render(f, reused);
    EXPECT_EQ(reused.width, w);
    EXPECT_EQ(reused.height, h);
    ASSERT_EQ(reused.rgba.size(), static_cast<std::size_t>(w * h * 4));
    EXPECT_TRUE(reused.rgba == fresh.rgba) << w << "x" << h;
  }
}

TEST(Canvas, TilesResolvedIntoAFramebufferEqualEachFrameRenderedAlone) {
  // The window's small multiples: tiles of different sizes side by side in one multisampled canvas,
  // resolved straight into the window's framebuffer at an offset, must be the frames `render` draws.
  auto& o = offscreen();
  render::Renderer& r = o.renderer();
  render::FrameDesc a, b;
  a.width = 121;
  a.height = 90;
  a.body = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  b.width = 120;
  b.height = 90;
  b.camera.yaw_deg = 20.0;
  b.trails.push_back({glm::vec4(1, 0, 0, 1), {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)}, 5.0f});
  b.ghosts.push_back({a.body, glm::vec3(0.2f, 0.4f, 0.9f), 0.3f});
  const pixels::Rgba8Image alone_a = o.render(a), alone_b = o.render(b);

  render::Renderbuffer colour;
  glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 260, 100);
  render::Framebuffer window;
  glBindFramebuffer(GL_FRAMEBUFFER, window.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  for (int pass = 0; pass < 2; ++pass) {  // the second resolves the same samples again (a still frame)
    if (pass == 0) {
      r.draw_canvas(241, 90, a.msaa_samples, a.background, {{&a, 0, 0}, {&b, 121, 0}});
    }
    r.resolve_into(window.id(), 7, 5);
    EXPECT_EQ(read_rect(window.id(), 7, 5, 121, 90), alone_a.rgba) << "pass " << pass;
    EXPECT_EQ(read_rect(window.id(), 7 + 121, 5, 120, 90), alone_b.rgba) << "pass " << pass;
  }
}
