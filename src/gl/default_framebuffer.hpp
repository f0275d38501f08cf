#pragma once
// The window's own framebuffer (name 0): presenting an offscreen image into it and reading it back.
#include "core/image.hpp"
#include "gl/framebuffer.hpp"

namespace lucerna::gl {

// Copies colour attachment 0 of `source` to the default framebuffer's back buffer byte for byte: with
// GL_FRAMEBUFFER_SRGB off a blit neither decodes the sRGB source nor encodes the destination, so the window shows
// the exact bytes that `lucerna render` writes to its PNG. Leaves the default framebuffer bound with a full viewport.
void present_to_default_framebuffer(const Framebuffer& source, int width, int height);

// The back buffer (what the next swap shows), bottom row first, alpha forced to opaque.
Image read_default_framebuffer(int width, int height);

}  // namespace lucerna::gl
