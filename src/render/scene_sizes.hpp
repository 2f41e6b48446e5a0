// The sizes of what the renderer draws around the body, in one place: the drawing (renderer.cpp)
// and the screen bounds that must contain it (screen_bounds.cpp) both read them.
#pragma once

#include <algorithm>

#include <glm/glm.hpp>

namespace render::sizes {

constexpr float kGroundZ = -1.15f;  // the ground grid's height: the body fits the unit sphere, always above

// Arrows: a shaft of the given radius, then a cone of kHeadRadius × it (world units).
constexpr float kBodyAxisScale = 1.45f;  // a body axis is its matrix column × this
constexpr float kBodyAxisRadius = 0.022f;
constexpr float kWorldAxisLength = 1.8f;
constexpr float kWorldAxisRadius = 0.010f;
constexpr float kHeadRadius = 2.6f;

// Gimbal rings, outer → inner, all outside the body; a torus tube of kRingTube × the radius, and a
// knob (a sphere) on each.
constexpr double kRingRadius[3] = {1.62, 1.46, 1.30};
constexpr float kRingTube = 0.016f;
constexpr float kKnobRadius = 0.055f;

// Axis letters beside the tips, in pixels before the frame's UI scale: letter height, offset of its
// centre from the tip, and the stroke width.
constexpr float kWorldLabelPx = 15.0f;
constexpr glm::vec2 kWorldLabelOffsetPx{14.0f, 6.0f};
constexpr float kBodyLabelPx = 11.0f;
constexpr glm::vec2 kBodyLabelOffsetPx{11.0f, 5.0f};
constexpr float kLabelStrokePx = 2.4f;

// The UI scale the line widths and letters are drawn at (FrameDesc::ui_scale, kept positive).
inline float drawn_scale(float ui_scale) { return std::max(ui_scale, 0.1f); }

}  // namespace render::sizes
