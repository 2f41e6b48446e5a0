// What a blit (glBlitFramebuffer) may copy on the two platforms. GL 3.3 copies samples between
// multisampled framebuffers of the same size, and resolves samples into any single-sampled one of the
// same size. ES 3.0 (§4.3.3, so WebGL2) refuses a blit into a multisampled framebuffer, and resolves
// samples only into the very format and rectangle read — a canvas's drawing buffer is of the browser's
// choosing. There the renderer draws what it would copy, and resolves into its own buffer first.
#pragma once

namespace render::gl {

#ifdef __EMSCRIPTEN__
inline constexpr bool kCopiesSamples = false;
inline constexpr bool kResolvesIntoTheCanvas = false;
#else
inline constexpr bool kCopiesSamples = true;
inline constexpr bool kResolvesIntoTheCanvas = true;
#endif

}  // namespace render::gl
