// The one OpenGL header of the renderer and everything above it: glad's GL 3.3 core loader on the
// desktop, the browser's WebGL2 (OpenGL ES 3.0) under Emscripten. The renderer uses only what both
// have; the few calls whose names differ (ES has no double-precision depth calls, and multisampling
// is always on in ES) go through the helpers below.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif

namespace render::gl {

// The first lines of every shader (shaders/*.glsl carry none): GLSL 330 core, or GLSL ES 3.00 with
// high precision (the lighting's specular power and the line widening need more than mediump).
#ifdef __EMSCRIPTEN__
inline constexpr const char* kShaderHeader = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
inline constexpr const char* kImGuiGlslVersion = "#version 300 es";  // ImGui's OpenGL 3 backend
inline void clear_depth(float depth) { glClearDepthf(depth); }
inline void depth_range(float near_z, float far_z) { glDepthRangef(near_z, far_z); }
inline void enable_multisample() {}  // ES rasterizes a multisampled target multisampled, always
#else
inline constexpr const char* kShaderHeader = "#version 330 core\n";
inline constexpr const char* kImGuiGlslVersion = "#version 330 core";
inline void clear_depth(float depth) { glClearDepth(depth); }
inline void depth_range(float near_z, float far_z) { glDepthRange(near_z, far_z); }
inline void enable_multisample() { glEnable(GL_MULTISAMPLE); }
#endif

}  // namespace render::gl
