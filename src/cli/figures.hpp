#pragma once
// Figures for slide decks: a scene's motion as one animated GIF, and every lecture step as a PNG (and GIF).
// Used by `orientlab render --animation` and `orientlab render --lecture-figures`.
#include <filesystem>
#include <string>

#include "cli/scene_render.hpp"
#include "image/image.hpp"
#include "scene/scene.hpp"

namespace cli {

struct AnimationOptions {
  int frames = 40;  // N >= 2
  int fps = 10;     // frames per second of the GIF (1 ... 100: GIF keeps 1/100 s delays); it loops forever
};

// True if the scene moves: an interpolation, an integration, or a lecture step (its view's own animation).
bool has_motion(const scene::Scene& s);

// Frame i of n: an interpolation at t = i/(n−1), an integration after its share of the steps (scene::frame_of),
// a lecture step i/fps seconds after it opens (so the GIF plays the step in real time).
scene::Scene moment_of(const scene::Scene& s, int i, int n, int fps);

// A scene resolved (scene::resolve, and its lecture step checked as app::render_with_panel does) without
// drawing it. Throws orient::InvalidRotation or std::invalid_argument, as SceneRenderer::render would.
void check_moment(const scene::Scene& s);
// Every moment of the n (moment_of) checked so before any file is written, so a later frame that cannot be
// drawn — an interpolation through the zero quaternion at t = 0.5 — leaves nothing behind. Nothing is kept
// (one resolved frame at a time).
void check_moments(const scene::Scene& s, int n, int fps);

// OUT.gif → OUT.scene.json: where a GIF's first frame's scene is written (a GIF has no room for it).
std::filesystem::path scene_beside(const std::filesystem::path& gif);

// std::invalid_argument if the scene has no motion, or its frames would not fit in memory (1 GiB of frames).
void check_animation(const scene::Scene& s, const AnimationOptions& a);

// Renders the n moments and writes them as one GIF (+ its scene beside it), atomically. Throws as
// SceneRenderer::render and image::write_gif; as check_animation first.
void write_animation(SceneRenderer& renderer, const scene::Scene& s, const std::filesystem::path& gif,
                     const AnimationOptions& a, image::Overwrite overwrite);

struct LectureFiguresOptions {
  std::filesystem::path dir;
  int width = 1280, height = 720;
  bool panel = false;     // the window's side panel beside the view (as the lecture goldens)
  bool animated = false;  // also a GIF of each step whose view animates
  AnimationOptions animation;
  bool force = false;
};

// Every lecture step as DIR/NN-slug.png (NN the slide, slug its title), with --animated the animated ones as
// DIR/NN-slug.gif too, one progress line per step on stdout, in one process (one GL context, OIIO loaded once).
// Throws std::invalid_argument in a build without the demo (it draws the lecture), image::Error on a write.
void write_lecture_figures(SceneRenderer& renderer, const LectureFiguresOptions& o);

// "Quaternion Interpolations: LERP" → "quaternion-interpolations-lerp" (ASCII letters and digits, '-' between).
std::string slug(const std::string& title);

}  // namespace cli
