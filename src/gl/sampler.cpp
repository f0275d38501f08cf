#include "gl/sampler.hpp"

#include <algorithm>

namespace lucerna::gl {

Sampler::Sampler(const SamplerDesc& desc) {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    handle_ = Handle<detail::delete_sampler>(id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, GLint(desc.min_filter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, GLint(desc.mag_filter));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, GLint(desc.wrap_s));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, GLint(desc.wrap_t));
    if (desc.anisotropy > 1.0f && epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic")) {
        GLfloat max_aniso = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_aniso);
        glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY, std::min(desc.anisotropy, max_aniso));
    }
}

}  // namespace lucerna::gl
