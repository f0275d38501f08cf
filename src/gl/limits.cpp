#include "gl/limits.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <initializer_list>

namespace lucerna::gl {

namespace {
int smallest_reported(std::initializer_list<GLint> values) {
    int smallest = 0;
    for (GLint v : values)
        if (v > 0) smallest = smallest == 0 ? v : std::min(smallest, int(v));
    return smallest;
}
}  // namespace

TargetLimits target_limits() {
    GLint texture = 0, renderbuffer = 0, framebuffer_width = 0, framebuffer_height = 0, viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &framebuffer_width);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &framebuffer_height);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    return {.texture_size = texture,
            .renderbuffer_size = renderbuffer,
            .max_width = smallest_reported({texture, renderbuffer, framebuffer_width, viewport[0]}),
            .max_height = smallest_reported({texture, renderbuffer, framebuffer_height, viewport[1]})};
}

}  // namespace lucerna::gl
