#include "render/environment_maps.hpp"

#include <algorithm>
#include <bit>
#include <chrono>

#include "common/bindings.h"

namespace lucerna {

namespace {

void dispatch_faces(int size) {
    glDispatchCompute(GLuint((size + 7) / 8), GLuint((size + 7) / 8), 6);
}

// The source cube's face size: about a quarter of the map's width (the same texel density at the equator), a power
// of two from 32 to kMaxSourceSize.
int source_face_size(const FloatImage& map) {
    const int quarter = std::max(map.width / 4, 1);
    return std::clamp(int(std::bit_ceil(unsigned(quarter))), 32, EnvironmentMaps::kMaxSourceSize);
}

// An RGBA16F cube map, trilinear (levels 0: the full chain).
gl::Texture cube_texture(int size, int levels, const char* name) {
    return gl::Texture({.target = GL_TEXTURE_CUBE_MAP,
                        .width = size,
                        .height = size,
                        .internal_format = GL_RGBA16F,
                        .levels = levels,
                        .min_filter = GL_LINEAR_MIPMAP_LINEAR,
                        .wrap = GL_CLAMP_TO_EDGE,
                        .debug_name = name});
}

}  // namespace

void EnvironmentMaps::sync(ShaderLibrary& shaders, const std::shared_ptr<const FloatImage>& map) {
    if (map == map_) return;
    map_ = map;
    if (!map || map->empty()) {
        equirect_ = {};
        source_ = {};
        prefiltered_ = {};
        irradiance_ = {};
        prefiltered_mips_ = 0;
        return;
    }
    if (!dfg_) build_dfg(shaders);
    build(shaders, *map);
}

void EnvironmentMaps::build_dfg(ShaderLibrary& shaders) {
    dfg_ = gl::Texture({.width = kDfgSize,
                        .height = kDfgSize,
                        .internal_format = GL_RG32F,
                        .levels = 1,
                        .wrap = GL_CLAMP_TO_EDGE,
                        .debug_name = "environment DFG"});
    const gl::Program& program = shaders.get(ProgramKey::compute_program("env_dfg.comp"));
    program.use();
    program.set("u_size", kDfgSize);
    program.set("u_samples", unsigned(kDfgSamples));
    glBindImageTexture(0, dfg_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
    glDispatchCompute(GLuint(kDfgSize / 8), GLuint(kDfgSize / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void EnvironmentMaps::build(ShaderLibrary& shaders, const FloatImage& map) {
    const auto start = std::chrono::steady_clock::now();
    // The map, rows from the top (the zenith at t = 0): wraps around in longitude, clamps at the poles.
    equirect_ = gl::Texture({.width = map.width,
                             .height = map.height,
                             .internal_format = GL_RGB32F,
                             .levels = 1,
                             .wrap = GL_CLAMP_TO_EDGE,
                             .debug_name = "environment map"});
    glTextureParameteri(equirect_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(equirect_.id(), 0, 0, 0, map.width, map.height, GL_RGB, GL_FLOAT, map.rgb.data());

    source_size_ = source_face_size(map);
    source_ = cube_texture(source_size_, 0, "environment cube");
    {
        const gl::Program& program = shaders.get(ProgramKey::compute_program("env_cube.comp"));
        program.use();
        program.set("u_size", source_size_);
        // Enough lookups per texel to cover the map's texels under it (2x2 at least, for antialiasing).
        const float ratio = float(map.width) / float(4 * source_size_);
        program.set("u_subsamples", std::clamp(int(std::ceil(ratio)) + 1, 2, 4));
        glBindTextureUnit(UNIT_ENV_EQUIRECT, equirect_.id());
        glBindImageTexture(0, source_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        dispatch_faces(source_size_);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
        glGenerateTextureMipmap(source_.id());
    }

    prefiltered_size_ = std::min(source_size_, kPrefilteredSize);
    prefiltered_mips_ = std::min(kPrefilteredMips, gl::Texture::full_mip_levels(prefiltered_size_, prefiltered_size_));
    prefiltered_ = cube_texture(prefiltered_size_, prefiltered_mips_, "environment pre-filtered");
    {
        const gl::Program& program = shaders.get(ProgramKey::compute_program("env_prefilter.comp"));
        program.use();
        program.set("u_source_size", float(source_size_));
        program.set("u_source_mips", float(gl::Texture::full_mip_levels(source_size_, source_size_)));
        program.set("u_samples", unsigned(kPrefilterSamples));
        glBindTextureUnit(UNIT_ENV_PREFILTERED, source_.id());
        for (int level = 0; level < prefiltered_mips_; ++level) {
            const int size = std::max(prefiltered_size_ >> level, 1);
            program.set("u_size", size);
            program.set("u_roughness", prefiltered_mips_ > 1 ? float(level) / float(prefiltered_mips_ - 1) : 0.0f);
            glBindImageTexture(0, prefiltered_.id(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            dispatch_faces(size);
        }
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    }

    // The irradiance from the source cube's mip of kIrradianceSourceSize texels (the source is at least that big).
    irradiance_ = cube_texture(kIrradianceSize, 1, "environment irradiance");
    glTextureParameteri(irradiance_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    {
        const gl::Program& program = shaders.get(ProgramKey::compute_program("env_irradiance.comp"));
        program.use();
        program.set("u_size", kIrradianceSize);
        program.set("u_source_size", kIrradianceSourceSize);
        const int level = std::countr_zero(unsigned(source_size_ / kIrradianceSourceSize));
        glBindImageTexture(0, irradiance_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        glBindImageTexture(1, source_.id(), level, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA16F);
        dispatch_faces(kIrradianceSize);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
        glBindImageTexture(1, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    }
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    glBindTextureUnit(UNIT_ENV_PREFILTERED, 0);
    glBindTextureUnit(UNIT_ENV_EQUIRECT, 0);
    glUseProgram(0);
    glFinish();  // once per map: its cost is measured, and the first frame is not charged for it
    last_build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void EnvironmentMaps::bind(bool on) const {
    on = on && source_;
    glBindTextureUnit(UNIT_ENV_PREFILTERED, on ? prefiltered_.id() : 0);
    glBindTextureUnit(UNIT_ENV_DFG, on ? dfg_.id() : 0);
    glBindTextureUnit(UNIT_ENV_EQUIRECT, on ? equirect_.id() : 0);
    glBindTextureUnit(UNIT_ENV_IRRADIANCE, on ? irradiance_.id() : 0);
}

std::size_t EnvironmentMaps::bytes() const {
    if (!source_) return 0;
    auto cube = [](int size, int levels) {
        std::size_t texels = 0;
        for (int l = 0; l < levels; ++l) texels += std::size_t(std::max(size >> l, 1)) * std::max(size >> l, 1);
        return texels * 6 * 8;  // RGBA16F
    };
    return std::size_t(map_->width) * map_->height * 12 +
           cube(source_size_, gl::Texture::full_mip_levels(source_size_, source_size_)) +
           cube(prefiltered_size_, prefiltered_mips_) + cube(kIrradianceSize, 1) + std::size_t(kDfgSize) * kDfgSize * 8;
}

std::vector<glm::vec4> EnvironmentMaps::read_irradiance(int face) const {
    std::vector<glm::vec4> texels(std::size_t(kIrradianceSize) * kIrradianceSize);
    glGetTextureSubImage(irradiance_.id(), 0, 0, 0, face, kIrradianceSize, kIrradianceSize, 1, GL_RGBA, GL_FLOAT,
                         GLsizei(texels.size() * sizeof(glm::vec4)), texels.data());
    return texels;
}

std::vector<glm::vec4> EnvironmentMaps::read_prefiltered(int level, int face) const {
    const int size = std::max(prefiltered_size_ >> level, 1);
    std::vector<glm::vec4> texels(std::size_t(size) * size);
    glGetTextureSubImage(prefiltered_.id(), level, 0, 0, face, size, size, 1, GL_RGBA, GL_FLOAT,
                         GLsizei(texels.size() * sizeof(glm::vec4)), texels.data());
    return texels;
}

std::vector<glm::vec2> EnvironmentMaps::read_dfg() const {
    std::vector<glm::vec2> texels(std::size_t(kDfgSize) * kDfgSize);
    glGetTextureImage(dfg_.id(), 0, GL_RG, GL_FLOAT, GLsizei(texels.size() * sizeof(glm::vec2)), texels.data());
    return texels;
}

}  // namespace lucerna
