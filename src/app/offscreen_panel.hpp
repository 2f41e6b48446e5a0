#pragma once
// The demo's frame WITH its side panel, rendered offscreen for a scene state with
// "ui_panel": true (golden frames "with the UI panel", issue 3 §5; `orientlab render`).
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace app {

// Lays the frame out as the window does at s.width × s.height — the 3D view on the left, the
// panel on the right, at the default UI scale for that height — and draws it: the scene through
// render::frame_from_scene (at the 3D view's size), the panel with the same ImGui code the window
// runs, for the state the scene describes (its orientation opens in the representation it is
// written in). A GL 3.3 core context must be current with glad loaded. Uses its own ImGui context
// (and restores the caller's), draws two ImGui frames so the layout settles. Deterministic.
// A scene with a "lecture" step is the window at that slide instead: the view's tiles, the caption
// band and (with ui_panel) the panel with the selector and slide list, after the frames of 1/60 s
// that reach the step's moment. Throws std::invalid_argument for a slide past the lecture's end
// ("/lecture/slide: …") or an OBJ mesh.
render::Image render_with_panel(const scene::Scene& s, render::Renderer& renderer, const render::Mesh* mesh);

}  // namespace app
