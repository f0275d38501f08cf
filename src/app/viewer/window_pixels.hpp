#pragma once
// Moving pixels into and out of the window's default framebuffer.
#include "core/image.hpp"
#include "gl/framebuffer.hpp"

namespace lucerna::viewer {

// Copies colour attachment 0 of `source` to the window's back buffer byte for byte: with GL_FRAMEBUFFER_SRGB off a
// blit neither decodes the sRGB source nor encodes the destination, so the window shows the exact bytes that
// `lucerna render` writes to its PNG. Leaves the default framebuffer bound with a full-window viewport.
void present_to_window(const gl::Framebuffer& source, int width, int height);

// The window's back buffer (what the next swap shows, UI included), bottom row first, alpha forced to opaque.
Image read_window(int width, int height);

}  // namespace lucerna::viewer
