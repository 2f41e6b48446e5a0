#include "platform/offscreen_render.hpp"

#include "render/mesh.hpp"

namespace platform {

OffscreenRenderer::OffscreenRenderer(Backend backend)
    : context_(make_offscreen_context(backend)), renderer_(std::make_unique<render::Renderer>()) {}

OffscreenRenderer::~OffscreenRenderer() {
  context_->make_current();  // GL objects are deleted in their own context, before it goes
  mesh_.reset();
  renderer_.reset();
}

const render::Mesh& OffscreenRenderer::upload(const render::MeshData& mesh) {
  context_->make_current();
  mesh_ = std::make_unique<render::Mesh>(mesh);
  return *mesh_;
}

pixels::Rgba8Image OffscreenRenderer::render(const render::FrameDesc& frame) {
  pixels::Rgba8Image image;
  render(frame, image);
  return image;
}

void OffscreenRenderer::render(const render::FrameDesc& frame, pixels::Rgba8Image& image) {
  context_->make_current();
  renderer_->render(frame);
  renderer_->read_rgba(image);
}

pixels::Rgba8Image render_offscreen(const render::FrameDesc& frame, Backend backend, const render::MeshData* mesh) {
  OffscreenRenderer offscreen(backend);
  render::FrameDesc f = frame;
  f.mesh = mesh ? &offscreen.upload(*mesh) : nullptr;
  return offscreen.render(f);
}

}  // namespace platform
