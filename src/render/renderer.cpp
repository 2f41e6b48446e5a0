#include "render/renderer.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/backdrop_cache.hpp"
#include "render/blit_rules.hpp"
#include "render/line_batch.hpp"
#include "render/mesh_loader.hpp"
#include "render/overlays.hpp"
#include "render/read_pixels.hpp"
#include "render/render_target.hpp"
#include "render/resolve_regions.hpp"
#include "render/scene_sizes.hpp"
#include "render/screen_bounds.hpp"
#include "render/shapes.hpp"
#include "render/view.hpp"

namespace render {
namespace {

using namespace sizes;

constexpr glm::vec3 kAxisColor[3] = {{0.90f, 0.12f, 0.10f}, {0.10f, 0.68f, 0.16f}, {0.12f, 0.32f, 0.95f}};
// World axes: the same hues as the body's, muted so the two triads are told apart — darker on a
// light background, lighter on a dark one.
constexpr glm::vec3 kWorldAxisOnLight[3] = {{0.62f, 0.10f, 0.08f}, {0.08f, 0.45f, 0.10f}, {0.10f, 0.20f, 0.62f}};
constexpr glm::vec3 kWorldAxisOnDark[3] = {{0.95f, 0.50f, 0.48f}, {0.50f, 0.88f, 0.52f}, {0.55f, 0.68f, 1.00f}};
constexpr glm::vec3 kLockColor(0.95f, 0.10f, 0.80f);  // magenta: no part of the scene uses it

// Model matrix placing a unit shape (along +z) as an arrow part from `from` along `dir`.
glm::mat4 along(glm::vec3 from, glm::vec3 dir, float length, float radius) {
  const glm::vec3 d = glm::normalize(dir);
  const glm::vec3 helper = std::abs(d.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(helper, d));
  const glm::vec3 w = glm::cross(d, u);
  return glm::mat4(glm::vec4(u * radius, 0), glm::vec4(w * radius, 0), glm::vec4(d * length, 0), glm::vec4(from, 1));
}

float luminance(glm::vec4 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

glm::vec3 contrast_gray(glm::vec4 background, float amount) {
  const float l = luminance(background);
  return l > 0.5f ? glm::vec3(l - amount) : glm::vec3(l + amount);
}

glm::vec3 world_axis_color(glm::vec4 background, int axis) {
  return luminance(background) > 0.5f ? kWorldAxisOnLight[axis] : kWorldAxisOnDark[axis];
}

}  // namespace

struct Renderer::Impl {
  Program mesh_program{embedded_shader("mesh.vert.glsl"), embedded_shader("mesh.frag.glsl")};
  Program depth_program{embedded_shader("mesh.vert.glsl"), embedded_shader("depth.frag.glsl")};
  Program line_program{embedded_shader("line.vert.glsl"), embedded_shader("line.frag.glsl")};
  Mesh airplane{builtin_airplane()};
  // Lean shapes: on llvmpipe a thin shape costs per triangle it spans, so the rings (a few pixels
  // thick) have 4 sides, the axis shafts 8 — at that size they still read as round.
  Mesh torus{shapes::torus(kRingTube, 64, 4)};
  Mesh cylinder{shapes::cylinder(8)};
  Mesh cone{shapes::cone(12)};
  Mesh sphere{shapes::sphere(8, 14)};
  LineBatch lines;
  RenderTarget target;
  BackdropCache backdrop_cache;
  bool backdrop_reused = false;
  View view{};
  bool direct_resolve_failed = false;  // resolve_into: the driver refused the multisample blit
  bool twin_copy_failed = !gl::kCopiesSamples;  // draw_backdrops: the driver refuses a copy within the canvas
  int backdrops_copied = 0;
  ResolveRegions regions;              // what of the canvas the resolved copy lacks
  long long resolved_pixels = 0;
  bool drawn_partly = false;  // the last canvas was drawn only where the resolved copy lacks it
  bool drawn_since_resolve = false;

  // Resolves into the target's single-sampled copy what it lacks of the canvas.
  void resolve_stale() {
    drawn_since_resolve = false;
    resolved_pixels = 0;
    for (const PixelRect& rect : regions.stale()) {
      target.resolve(rect.x0, rect.y0, rect.x1, rect.y1);
      resolved_pixels += rect.area();
    }
    regions.copied();
  }

  void use_mesh_program(const FrameDesc& f) {
    mesh_program.use();
    mesh_program.set("u_view_proj", view.view_proj);
    mesh_program.set("u_eye", view.eye);
    // Lights in camera space (upper left key, right fill), expressed in the world.
    mesh_program.set("u_key_dir", glm::normalize(-0.45f * view.right + 0.75f * view.up - 0.55f * view.forward));
    mesh_program.set("u_fill_dir", glm::normalize(0.8f * view.right - 0.1f * view.up - 0.5f * view.forward));
    (void)f;
  }

  void draw_shaded(const Mesh& mesh, const glm::mat4& model, const glm::mat3& normal_matrix, bool mirrored,
                   glm::vec4 tint, float tint_amount) {
    mesh_program.set("u_model", model);
    mesh_program.set("u_normal_matrix", normal_matrix);
    mesh_program.set("u_mirrored", mirrored ? 1 : 0);
    mesh_program.set("u_tint", tint);
    mesh_program.set("u_tint_amount", tint_amount);
    mesh_program.set("u_ghost", tint.a < 1.0f ? 1 : 0);
    mesh.draw();
  }

  // The overlay shapes (shapes.cpp) are closed and wound counter-clockwise seen from outside, and
  // placed by non-singular maps: their back faces are never seen, so they are culled — on llvmpipe
  // a frame's cost grows with its triangle count (the rings alone were ~40 % of a window frame).
  void draw_shape(const Mesh& mesh, const glm::mat4& model, glm::vec3 color) {
    const glm::dmat3 linear(model);
    const bool mirrored = glm::determinant(linear) < 0.0;
    glEnable(GL_CULL_FACE);
    glCullFace(mirrored ? GL_FRONT : GL_BACK);
    draw_shaded(mesh, model, overlay::normal_matrix(linear), mirrored, glm::vec4(color, 1), 1);
    glDisable(GL_CULL_FACE);
  }

  void draw_body(const Mesh& mesh, const glm::dmat3& body, glm::vec4 tint, float tint_amount) {
    draw_shaded(mesh, glm::mat4(glm::mat3(body)), overlay::normal_matrix(body), glm::determinant(body) < 0.0, tint,
                tint_amount);
  }

  void draw_arrow(glm::vec3 dir, float length, float radius, glm::vec3 color) {
    if (length <= 1e-6f) return;
    const float head = std::min(0.18f, 0.5f * length), head_radius = radius * kHeadRadius;
    draw_shape(cylinder, along(glm::vec3(0), dir, length - head, radius), color);
    draw_shape(cone, along(dir * ((length - head) / glm::length(dir)), dir, head, head_radius), color);
  }

  // The ground grid: translucent lines, no depth writes (the line program stays in use).
  void draw_grid(const FrameDesc& f) {
    line_program.use();
    line_program.set("u_view_proj", view.view_proj);
    line_program.set("u_viewport", view.viewport);
    glDepthMask(GL_FALSE);
    lines.clear();
    overlay::add_grid(lines, kGroundZ, 3.0f, 0.5f, 2, contrast_gray(f.background, 0.45f));
    lines.draw(line_program, 1.6f * drawn_scale(f.ui_scale));
    glDepthMask(GL_TRUE);
  }

  void draw_gimbal(const GimbalRings& g) {
    const auto poses = overlay::gimbal_ring_poses(g);
    const bool locked = g.locked;
    for (int k = 0; k < 3; ++k) {
      const overlay::RingPose& p = poses[static_cast<std::size_t>(k)];
      // Ring coordinates: torus z → the ring's axis, torus x → the next axis (where the knob sits).
      glm::dmat3 place(0.0);
      place[0][(p.axis + 1) % 3] = 1.0;
      place[1][(p.axis + 2) % 3] = 1.0;
      place[2][p.axis] = 1.0;
      const glm::dmat3 linear = p.frame * place * kRingRadius[k];
      const bool highlight = locked && k != 1;
      const glm::vec3 color = highlight ? kLockColor : kAxisColor[p.axis];
      draw_shape(torus, glm::mat4(glm::mat3(linear)), color);
      const glm::vec3 knob = glm::vec3(linear[0]);
      draw_shape(sphere, glm::translate(glm::mat4(1.0f), knob) * glm::scale(glm::mat4(1.0f), glm::vec3(kKnobRadius)),
                 color * 0.8f);
    }
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

const Mesh& Renderer::airplane() const { return impl_->airplane; }
bool Renderer::backdrop_reused() const { return impl_->backdrop_reused; }
long long Renderer::resolved_pixels() const { return impl_->resolved_pixels; }
int Renderer::backdrops_copied() const { return impl_->backdrops_copied; }
int Renderer::samples() const { return impl_->target.samples(); }
int Renderer::max_samples() const { return RenderTarget::max_samples(); }
GLuint Renderer::framebuffer() const { return impl_->target.draw_framebuffer(); }

namespace {

void clear_depth() {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // as clear_to leaves it: both paths draw alike
  glDepthMask(GL_TRUE);
  gl::clear_depth(1.0f);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void clear_to(glm::vec4 background) {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(background.r, background.g, background.b, background.a);
  gl::clear_depth(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

CanvasBackdrop backdrop_of(int width, int height, int samples, glm::vec4 background, const std::vector<CanvasTile>& tiles,
                           const Mesh& airplane) {
  CanvasBackdrop b{width, height, samples, background, {}};
  for (const CanvasTile& t : tiles) {
    const FrameDesc& f = *t.frame;
    const Mesh& mesh = f.mesh ? *f.mesh : airplane;
    b.tiles.push_back({t.x, t.y, f.width, f.height, f.background, f.camera, f.grid, f.ui_scale, f.ghosts,
                       f.ghosts.empty() ? 0 : mesh.serial()});
  }
  return b;
}

// The canvas's parts, in canvas pixels (screen_bounds.hpp).
CanvasState canvas_state(const CanvasBackdrop& backdrop, const std::vector<CanvasTile>& tiles, const Mesh& airplane) {
  CanvasState state{backdrop, {}};
  for (const CanvasTile& t : tiles) {
    const Mesh& mesh = t.frame->mesh ? *t.frame->mesh : airplane;
    std::vector<ScreenPart>& parts = state.parts.emplace_back(screen_parts(*t.frame, mesh));
    for (ScreenPart& p : parts) p.rect = p.rect.moved(t.x, t.y);
  }
  return state;
}

}  // namespace

void Renderer::draw_canvas(int width, int height, int samples, glm::vec4 background, const std::vector<CanvasTile>& tiles) {
  Impl& r = *impl_;
  if (r.target.ensure(width, height, samples)) r.regions.lost();  // (new buffers: the copy is gone)
  r.target.bind_for_drawing();
  glDisable(GL_SCISSOR_TEST);
  r.drawn_since_resolve = true;
  r.backdrops_copied = 0;
  const CanvasBackdrop backdrop = backdrop_of(width, height, r.target.samples(), background, tiles, r.airplane);
  CanvasState state = canvas_state(backdrop, tiles, r.airplane);
  // Drawn only where it will be resolved, if the resolved copy holds the rest (resolve_regions.hpp):
  // while the race plays, the kept backdrop's copy back is then a quarter of the canvas's samples.
  const std::optional<std::vector<PixelRect>> only = r.regions.drawing_rects(state);
  r.drawn_partly = only.has_value();
  // Each tile's scissors: the tile, or its parts of `only` (maybe none). They do not overlap: a
  // blended pixel drawn twice would blend twice.
  std::vector<std::vector<PixelRect>> clips;
  for (const CanvasTile& t : tiles) {
    const PixelRect tile{t.x, t.y, t.x + t.frame->width, t.y + t.frame->height};
    std::vector<PixelRect>& c = clips.emplace_back();
    if (!only) c.push_back(tile);
    else
      for (const PixelRect& o : *only)
        if (const PixelRect in = intersect(o, tile); !in.empty()) c.push_back(in);
  }
  // 1. The backdrop (backgrounds, grids, ghosts) — kept from an earlier frame if it did not change.
  r.backdrop_reused = only ? r.backdrop_cache.restore(backdrop, r.target.draw_framebuffer(), *only)
                           : r.backdrop_cache.restore(backdrop, r.target.draw_framebuffer());
  if (r.backdrop_reused) {
    clear_depth();
  } else {
    // The whole canvas cleared at once: on llvmpipe a full clear is cheap, a scissored one is a quad
    // drawn over every sample (per tile, it cost the demo milliseconds a frame).
    clear_to(background);
    // A backdrop that changes from frame to frame (the integration race's exact ghost) would not be
    // kept, so it is drawn only where the canvas is: outside `only` the resolved copy holds the
    // canvas, and these samples are not resolved there. Any other is drawn whole, whatever is drawn
    // of the rest: the backdrop cache keeps only whole ones.
    const bool in_part = only && !r.backdrop_cache.would_keep(backdrop);
    std::vector<std::vector<PixelRect>> where = clips;
    if (!in_part)
      for (std::size_t i = 0; i < tiles.size(); ++i)
        where[i] = {{tiles[i].x, tiles[i].y, tiles[i].x + tiles[i].frame->width, tiles[i].y + tiles[i].frame->height}};
    draw_backdrops(backdrop, tiles, where, background);
    if (in_part) r.backdrop_cache.pass(backdrop);
    else r.backdrop_cache.offer(backdrop, r.target.draw_framebuffer());
  }
  // 2. Everything else over it: in the nearer half of the depth range, so in front of every ghost
  // (which keep the farther half) without clearing their depth — a clear is paid per sample.
  gl::depth_range(0.0f, 0.5f);
  for (std::size_t i = 0; i < tiles.size(); ++i)
    for (const PixelRect& clip : clips[i]) {
      enter_tile(*tiles[i].frame, tiles[i].x, tiles[i].y, clip);
      draw_foreground(*tiles[i].frame);
    }
  gl::depth_range(0.0f, 1.0f);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glUseProgram(0);
  r.target.bind_for_drawing();  // leave the canvas's framebuffer bound (whole)
  r.regions.drawn(std::move(state));
}

namespace {

bool same_but_place(const TileBackdrop& a, const TileBackdrop& b) {
  return a.width == b.width && a.height == b.height && a.background == b.background && a.camera == b.camera &&
         a.grid == b.grid && a.ui_scale == b.ui_scale && a.ghosts == b.ghosts && a.ghost_mesh == b.ghost_mesh;
}

// For each tile with ghosts, an earlier tile whose backdrop is the same but for its place, or -1.
std::vector<int> twins_of(const CanvasBackdrop& b) {
  std::vector<int> twin(b.tiles.size(), -1);
  for (std::size_t i = 0; i < b.tiles.size(); ++i)
    for (std::size_t j = 0; j < i && twin[i] < 0; ++j)
      if (twin[j] < 0 && !b.tiles[i].ghosts.empty() && same_but_place(b.tiles[i], b.tiles[j]) &&
          (b.tiles[i].x != b.tiles[j].x || b.tiles[i].y != b.tiles[j].y))  // (not onto itself)
        twin[i] = static_cast<int>(j);
  return twin;
}

}  // namespace

// Tiles with the same backdrop but for its place (the integration race's three tiles behind its
// exact ghost, which moves every step) are drawn once: the first of them, also where the others
// need it, and its samples copied into theirs — on llvmpipe a copy of samples costs a fraction of
// drawing a ghost into them. (The copy's depth is not needed: the foreground is nearer than any
// ghost, draw_canvas.)
void Renderer::draw_backdrops(const CanvasBackdrop& backdrop, const std::vector<CanvasTile>& tiles,
                              const std::vector<std::vector<PixelRect>>& clips, glm::vec4 background) {
  Impl& r = *impl_;
  const std::vector<int> twin = r.twin_copy_failed ? std::vector<int>(tiles.size(), -1) : twins_of(backdrop);
  const auto offset = [&](std::size_t i) {
    const CanvasTile &from = tiles[static_cast<std::size_t>(twin[i])], &to = tiles[i];
    return glm::ivec2(from.x - to.x, from.y - to.y);
  };
  std::vector<std::vector<PixelRect>> drawn = clips;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (twin[i] < 0) continue;
    const glm::ivec2 d = offset(i);
    for (const PixelRect& c : clips[i]) drawn[static_cast<std::size_t>(twin[i])].push_back(c.moved(d.x, d.y));
  }
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (twin[i] >= 0) continue;
    // (drawn once each: a blended pixel drawn twice would blend twice; up to its own rectangles and
    // those of three twins, the integration race's)
    if (drawn[i].size() != clips[i].size()) drawn[i] = cluster_rects(drawn[i], 4 * kMaxRectsPerTile);
    for (const PixelRect& clip : drawn[i]) {
      const CanvasTile& t = tiles[i];
      enter_tile(*t.frame, t.x, t.y, clip);
      if (t.frame->background != background) clear_to(t.frame->background);  // (scissored: in the clip)
      draw_backdrop(*t.frame);
    }
  }
  glDisable(GL_SCISSOR_TEST);  // (a blit obeys the scissor)
  r.backdrops_copied = static_cast<int>(std::count_if(twin.begin(), twin.end(), [](int t) { return t >= 0; }));
  if (r.backdrops_copied == 0) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  const GLuint fb = r.target.draw_framebuffer();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (twin[i] < 0) continue;
    const glm::ivec2 d = offset(i);
    for (const PixelRect& c : clips[i]) {
      const PixelRect s = c.moved(d.x, d.y);
      glBlitFramebuffer(s.x0, s.y0, s.x1, s.y1, c.x0, c.y0, c.x1, c.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  if (glGetError() == GL_NO_ERROR) return;
  // A driver refusing a copy of samples within a framebuffer: each tile drawn, from now on.
  r.twin_copy_failed = true;
  r.backdrops_copied = 0;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (twin[i] < 0) continue;
    for (const PixelRect& clip : clips[i]) {
      enter_tile(*tiles[i].frame, tiles[i].x, tiles[i].y, clip);
      clear_to(tiles[i].frame->background);
      draw_backdrop(*tiles[i].frame);
    }
  }
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::enter_tile(const FrameDesc& f, int x, int y, const PixelRect& clip) {
  impl_->view = make_view(f);
  // The scissor keeps everything drawn, even the labels drawn without depth test, inside the tile
  // (or the part of it drawn).
  glEnable(GL_SCISSOR_TEST);
  glScissor(clip.x0, clip.y0, clip.x1 - clip.x0, clip.y1 - clip.y0);
  glViewport(x, y, f.width, f.height);
}

void Renderer::draw_backdrop(const FrameDesc& f) {
  Impl& r = *impl_;
  const View& v = r.view;
  const Mesh& mesh = f.mesh ? *f.mesh : r.airplane;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // a mirroring body matrix flips the winding; lighting is two-sided
  gl::enable_multisample();
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // The ground grid, seen from above: under everything (from below it is in front: draw_foreground).
  const bool grid_under = f.grid && !below_ground(v);
  if (grid_under) r.draw_grid(f);
  // The ghosts (e.g. an interpolation's keys) behind the body, as onion skins: each shows its outer
  // skin once (no dark inner layers), and the body, drawn over them later, is never veiled by them.
  gl::depth_range(0.5f, 1.0f);  // the farther half: the foreground's is the nearer (draw_canvas)
  for (std::size_t k = 0; k < f.ghosts.size(); ++k) {
    const Ghost& g = f.ghosts[k];
    const glm::vec4 tint(g.color, std::clamp(g.alpha, 0.0f, 1.0f));
    if (k == 0 && !grid_under) {
      // Over the bare background: one opaque pass, each fragment its blend with the background
      // worked out in the shader, the nearest kept by the depth test — the two passes' picture (to
      // a level of rounding) at half their cost (the integration race draws its exact ghost, which
      // moves every step, in three tiles: ~6 % of its frame's work).
      glDisable(GL_BLEND);
      r.use_mesh_program(f);
      r.mesh_program.set("u_blend_under", 1);
      r.mesh_program.set("u_under", f.background);
      r.draw_body(mesh, g.body, tint, 0.55f);
      r.mesh_program.set("u_blend_under", 0);
      glEnable(GL_BLEND);
      continue;
    }
    // Over other things: a depth-only pass, then its colour blended in where it is its own
    // front-most surface.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    r.depth_program.use();
    r.depth_program.set("u_view_proj", v.view_proj);
    r.depth_program.set("u_model", glm::mat4(glm::mat3(g.body)));
    mesh.draw();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_EQUAL);
    r.use_mesh_program(f);
    r.draw_body(mesh, g.body, tint, 0.55f);
    glDepthFunc(GL_LEQUAL);
  }
  gl::depth_range(0.0f, 1.0f);
  glDisable(GL_BLEND);
}

void Renderer::draw_foreground(const FrameDesc& f) {
  Impl& r = *impl_;
  const View& v = r.view;
  const Mesh& mesh = f.mesh ? *f.mesh : r.airplane;
  const float s = drawn_scale(f.ui_scale);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  gl::enable_multisample();

  // 1. Opaque: the body, its axes, the world axes, the gimbal rings.
  r.use_mesh_program(f);
  r.draw_body(mesh, f.body, glm::vec4(1.0f), 0.0f);
  if (f.body_axes)
    for (int a = 0; a < 3; ++a) {
      const glm::vec3 column(f.body[a]);  // body axis a in the world: the matrix's column a
      r.draw_arrow(column, kBodyAxisScale * glm::length(column), kBodyAxisRadius, kAxisColor[a]);
    }
  if (f.world_axes)
    for (int a = 0; a < 3; ++a) {
      glm::vec3 e(0.0f);
      e[a] = 1.0f;
      r.draw_arrow(e, kWorldAxisLength, kWorldAxisRadius, world_axis_color(f.background, a));
    }
  if (f.gimbal) r.draw_gimbal(*f.gimbal);

  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  r.line_program.use();
  r.line_program.set("u_view_proj", v.view_proj);
  r.line_program.set("u_viewport", v.viewport);

  // 2. Trails: polylines, hidden by the body where it is in front; the grid seen from below, over
  // the opaque parts as it is in front of them (translucent, no depth writes).
  if (f.grid && below_ground(v)) r.draw_grid(f);
  for (const Trail& t : f.trails) {
    r.lines.clear();
    for (std::size_t k = 0; k + 1 < t.points.size(); ++k)
      r.lines.segment(glm::vec3(t.points[k]), glm::vec3(t.points[k + 1]), t.color);
    r.lines.draw(r.line_program, t.width_px * s);
  }

  // 3. Labels on top of everything.
  glDisable(GL_DEPTH_TEST);
  r.lines.clear();
  if (f.world_axes)
    for (int a = 0; a < 3; ++a) {
      glm::vec3 tip(0.0f);
      tip[a] = kWorldAxisLength;  // beside the tip (right of it), kept in the frame
      overlay::add_label(r.lines, static_cast<char>('X' + a), tip, kWorldLabelPx * s,
                         glm::vec4(world_axis_color(f.background, a), 1),
                         label_offset_in_frame(v, tip, kWorldLabelPx * s, kWorldLabelOffsetPx * s, kLabelStrokePx * s));
    }
  if (f.body_axes)
    for (int a = 0; a < 3; ++a) {
      const glm::vec3 column(f.body[a]);
      const float length = glm::length(column);
      if (length < 1e-6f) continue;
      const glm::vec3 tip = column * kBodyAxisScale;
      overlay::add_label(r.lines, static_cast<char>('x' + a), tip, kBodyLabelPx * s, glm::vec4(kAxisColor[a], 1),
                         label_offset_in_frame(v, tip, kBodyLabelPx * s, kBodyLabelOffsetPx * s, kLabelStrokePx * s));
    }
  r.lines.draw(r.line_program, kLabelStrokePx * s);

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
}

void Renderer::end_frame() { impl_->resolve_stale(); }

void Renderer::present(GLuint framebuffer, int width, int height) {
  present(framebuffer, 0, 0, width, height);
}

void Renderer::present(GLuint framebuffer, int x, int y, int width, int height) {
  const RenderTarget& t = impl_->target;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.resolved_framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  const GLenum filter = (width == t.width() && height == t.height()) ? GL_NEAREST : GL_LINEAR;
  glBlitFramebuffer(0, 0, t.width(), t.height(), x, y, x + width, y + height, GL_COLOR_BUFFER_BIT, filter);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

// Most of the canvas moving (a drag, a changed view): resolved straight into the target, the
// cheapest then. Otherwise only what changed is resolved into the copy, which is copied — a
// single-sampled copy costs a fraction of a resolve (llvmpipe, slide 18: offscreen a memcpy; into
// an X window, of another format, a shader: ≈ 1.6 ms against ≈ 3.8 for the whole resolve).
// Resolved again without a new drawing (a still frame after a drag): refills the copy, once.
bool Renderer::resolves_directly() const {
  const Impl& r = *impl_;
  const double canvas = static_cast<double>(r.target.width()) * r.target.height();
  const bool mostly_changed =
      r.drawn_since_resolve && static_cast<double>(r.regions.changed_area()) > kMostlyChanged * canvas;
  return gl::kResolvesIntoTheCanvas && !r.direct_resolve_failed && !r.drawn_partly && mostly_changed;
}

std::vector<PixelRect> Renderer::changes_to_present() const {
  if (resolves_directly()) return {PixelRect{0, 0, impl_->target.width(), impl_->target.height()}};
  return impl_->regions.stale();
}

void Renderer::resolve_into(GLuint framebuffer, int x, int y) {
  const RenderTarget& t = impl_->target;
  resolve_into(framebuffer, x, y, {PixelRect{0, 0, t.width(), t.height()}});
}

void Renderer::resolve_into(GLuint framebuffer, int x, int y, const std::vector<PixelRect>& present_only) {
  Impl& r = *impl_;
  const RenderTarget& t = r.target;
  glDisable(GL_SCISSOR_TEST);  // a blit obeys the scissor
  const long long canvas = static_cast<long long>(t.width()) * t.height();
  if (resolves_directly()) {
    while (glGetError() != GL_NO_ERROR) {
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.draw_framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, t.width(), t.height(), x, y, x + t.width(), y + t.height(), GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    // GL before 4.4 forbids a multisample resolve into a framebuffer of another format, and a driver
    // may force multisampling onto a window: then the blit is refused (nothing copied), and from
    // now on the frame is resolved into the renderer's own buffer first and copied from there.
    if (glGetError() == GL_NO_ERROR) {
      r.regions.lost();
      r.drawn_since_resolve = false;
      r.resolved_pixels = canvas;
      return;
    }
    r.direct_resolve_failed = true;
  }
  r.resolve_stale();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.resolved_framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  for (const PixelRect& p : present_only) {
    const PixelRect c = intersect(p, {0, 0, t.width(), t.height()});
    if (c.empty()) continue;
    glBlitFramebuffer(c.x0, c.y0, c.x1, c.y1, x + c.x0, y + c.y0, x + c.x1, y + c.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

pixels::Rgba8Image Renderer::read_rgba() {
  pixels::Rgba8Image image;
  read_rgba(image);
  return image;
}

void Renderer::read_rgba(pixels::Rgba8Image& image) {
  const RenderTarget& t = impl_->target;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.resolved_framebuffer());
  read_pixels(t.width(), t.height(), image);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace render
