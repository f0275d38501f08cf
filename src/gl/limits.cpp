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

std::vector<int> msaa_sample_counts() {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    GLint color = 0, depth = 0;
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
    std::vector<int> counts{1};
    for (int n = 2; n <= std::min({max_samples, color, depth}); n *= 2) {
        bool everywhere = true;
        for (GLenum format : {GLenum(GL_RGBA16F), GLenum(GL_SRGB8_ALPHA8), GLenum(GL_RG16), GLenum(GL_RGBA32F),
                              GLenum(GL_DEPTH32F_STENCIL8)}) {
            GLint number = 0;
            glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, format, GL_NUM_SAMPLE_COUNTS, 1, &number);
            std::vector<GLint> offered(std::size_t(std::max(number, 0)));
            if (number > 0)
                glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, format, GL_SAMPLES, number, offered.data());
            if (std::find(offered.begin(), offered.end(), n) == offered.end()) everywhere = false;
        }
        if (everywhere) counts.push_back(n);
    }
    return counts;
}

}  // namespace lucerna::gl
