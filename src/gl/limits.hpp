#pragma once
// What the driver allows for render targets (asked of the current context).

namespace lucerna::gl {

struct TargetLimits {
    int texture_size = 0;       // GL_MAX_TEXTURE_SIZE
    int renderbuffer_size = 0;  // GL_MAX_RENDERBUFFER_SIZE
    int max_width = 0;          // the smallest of those, GL_MAX_FRAMEBUFFER_WIDTH and GL_MAX_VIEWPORT_DIMS[0]
    int max_height = 0;         // the same with GL_MAX_FRAMEBUFFER_HEIGHT and GL_MAX_VIEWPORT_DIMS[1]
};

// Needs a current context. A limit the driver does not report (0) is left out of the minimum.
TargetLimits target_limits();

}  // namespace lucerna::gl
