#include "cli/scene_render.hpp"

#include "app/offscreen_panel.hpp"
#include "platform/offscreen_render.hpp"
#include "render/frame_from_scene.hpp"
#include "render/mesh.hpp"

namespace cli {

struct SceneRenderer::Impl {
  explicit Impl(platform::Backend backend) : offscreen(backend) {}
  platform::OffscreenRenderer offscreen;
  std::string mesh_name;  // the OBJ currently uploaded ("" = none)
  const render::Mesh* mesh = nullptr;
};

SceneRenderer::SceneRenderer(platform::Backend backend) : impl_(std::make_unique<Impl>(backend)) {}
SceneRenderer::~SceneRenderer() = default;

pixels::Rgba8Image SceneRenderer::render(const scene::Scene& s) {
  const render::Mesh* mesh = nullptr;
  if (s.mesh != scene::kBuiltinAirplane) {
    if (impl_->mesh_name != s.mesh) {  // consecutive scenes with one OBJ load it once
      impl_->mesh = &impl_->offscreen.upload(*render::load_scene_mesh(s));
      impl_->mesh_name = s.mesh;
    }
    mesh = impl_->mesh;
  }
  if (s.overlays.ui_panel || s.lecture) {  // the demo's own panel and lecture views draw these
    impl_->offscreen.context().make_current();
    return app::render_with_panel(s, impl_->offscreen.renderer(), mesh);
  }
  return impl_->offscreen.render(render::frame_from_scene(s, mesh));
}

}  // namespace cli
