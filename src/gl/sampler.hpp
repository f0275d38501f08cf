#pragma once
// One GL sampler object: how a texture unit filters and wraps, independent of the texture bound there (glTF
// samplers; textures made for OBJ maps keep their own parameters and are sampled with no sampler bound).
#include "gl/handle.hpp"

namespace lucerna::gl {

struct SamplerDesc {
    GLenum min_filter = GL_LINEAR_MIPMAP_LINEAR;
    GLenum mag_filter = GL_LINEAR;
    GLenum wrap_s = GL_REPEAT;
    GLenum wrap_t = GL_REPEAT;
    float anisotropy = 1.0f;  // 1: off
};

class Sampler {
public:
    Sampler() = default;
    explicit Sampler(const SamplerDesc& desc);
    // Binds to `unit` (0 unbinds: the texture's own parameters apply).
    static void bind(GLuint unit, const Sampler* sampler) { glBindSampler(unit, sampler ? sampler->id() : 0u); }
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return bool(handle_); }

private:
    Handle<detail::delete_sampler> handle_;
};

}  // namespace lucerna::gl
