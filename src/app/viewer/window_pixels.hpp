#pragma once
// Moving pixels into and out of the window (through the gl layer's default framebuffer).
#include "core/image.hpp"
#include "gl/default_framebuffer.hpp"

namespace lucerna::viewer {

// Shows `source` in the window exactly as `lucerna render` would write it to a PNG.
inline void present_to_window(const gl::Framebuffer& source, int width, int height) {
    gl::present_to_default_framebuffer(source, width, height);
}

// The window's back buffer (what the next swap shows, UI included), bottom row first, alpha forced to opaque.
inline Image read_window(int width, int height) {
    return gl::read_default_framebuffer(width, height);
}

}  // namespace lucerna::viewer
