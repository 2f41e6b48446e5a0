#pragma once
// "Render this scene to pixels, offscreen": the one function `orientlab render`, `orientlab golden` and the tests
// call. Scene → (scene::resolve, render::frame_from_scene) → platform::OffscreenRenderer → RGBA8, no display.
#include <memory>
#include <string>

#include "image/image.hpp"
#include "platform/offscreen_context.hpp"
#include "scene/scene.hpp"

namespace cli {

// Scenes with "ui_panel": true or a "lecture" step are drawn by the interactive demo's app::render_with_panel (the
// window's own ImGui panel and lecture views, offscreen).
// One offscreen context for many scenes (the shaders are compiled once). Not thread-safe.
class SceneRenderer {
 public:
  explicit SceneRenderer(platform::Backend backend);  // throws std::runtime_error (no context, shaders)
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Throws render::MeshError (bad OBJ), orient::InvalidRotation or std::invalid_argument (a lecture slide past
  // the end, an OBJ in a lecture step), std::runtime_error (GL).
  pixels::Rgba8Image render(const scene::Scene& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cli
