// "Render this frame to pixels, offscreen": context + renderer + readback in one place, for
// `orientlab render`, the golden-image check and the tests. No display needed.
#pragma once

#include <memory>

#include "platform/offscreen_context.hpp"
#include "render/frame.hpp"
#include "render/mesh_data.hpp"
#include "render/renderer.hpp"

namespace platform {

// Keeps one context and renderer alive for many frames (shader compilation happens once).
class OffscreenRenderer {
 public:
  explicit OffscreenRenderer(Backend backend);  // throws std::runtime_error (context, shaders)
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Uploads a mesh in this context; pass its address as FrameDesc::mesh. Replaces the previous one.
  const render::Mesh& upload(const render::MeshData& mesh);
  pixels::Rgba8Image render(const render::FrameDesc& frame);
  // The same into `image`, reusing its buffer.
  void render(const render::FrameDesc& frame, pixels::Rgba8Image& image);

  OffscreenContext& context() { return *context_; }
  render::Renderer& renderer() { return *renderer_; }

 private:
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::Mesh> mesh_;
};

// One frame, start to finish. `mesh` (optional) is drawn instead of the built-in airplane;
// frame.mesh is ignored (a GPU mesh belongs to another context).
pixels::Rgba8Image render_offscreen(const render::FrameDesc& frame, Backend backend,
                               const render::MeshData* mesh = nullptr);

}  // namespace platform
