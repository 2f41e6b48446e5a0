#pragma once
// Reading GL pixels back into the program's one image type, in PNG order.
#include "pixels/rgba8_image.hpp"

namespace render {

// The bottom-left width × height rectangle of the bound GL_READ_FRAMEBUFFER into `image`, top row first
// (GL's rows go bottom-up), reusing its buffer: a fresh megabyte per frame costs more in page faults than
// the readback itself.
void read_pixels(int width, int height, pixels::Rgba8Image& image);

// Every alpha set to 255: a window's or a panel frame's alpha is whatever blending left there, not coverage.
void make_opaque(pixels::Rgba8Image& image);

}  // namespace render
