#pragma once
// What the driver allows for render targets (asked of the current context).

#include <vector>

namespace lucerna::gl {

struct TargetLimits {
    int texture_size = 0;       // GL_MAX_TEXTURE_SIZE
    int renderbuffer_size = 0;  // GL_MAX_RENDERBUFFER_SIZE
    int max_width = 0;          // the smallest of those, GL_MAX_FRAMEBUFFER_WIDTH and GL_MAX_VIEWPORT_DIMS[0]
    int max_height = 0;         // the same with GL_MAX_FRAMEBUFFER_HEIGHT and GL_MAX_VIEWPORT_DIMS[1]
};

// Needs a current context. A limit the driver does not report (0) is left out of the minimum.
TargetLimits target_limits();

// The multisample counts (1 first, then 2, 4, 8, ...) that every render-target format of a multisampled frame
// supports (its colour, the G-buffer's, the light accumulation's and the depth-stencil), as the driver reports them.
std::vector<int> msaa_sample_counts();

}  // namespace lucerna::gl
