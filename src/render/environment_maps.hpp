#pragma once
// The environment on the GPU: what image-based lighting samples (common/environment.glsl), made from an
// equirectangular map by compute shaders once per map (docs/environment.md):
//   env_cube.comp       the map into a cube (face size from the map's width, at most 512) with its mip chain;
//   env_prefilter.comp  a cube pre-filtered for GGX, one perceptual roughness per mip (mip m: roughness m / (mips-1));
//   env_irradiance.comp the irradiance / pi as a small cube (every texel integrates the source's 32-texel mip);
//   env_dfg.comp        the DFG table (once per renderer: it depends on no map).
// The background samples the map itself (sharp) or a pre-filtered mip (blurred).
#include <cstddef>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "assets/hdr_image.hpp"
#include "gl/buffer.hpp"
#include "gl/texture.hpp"
#include "render/shader_library.hpp"

namespace lucerna {

class EnvironmentMaps {
public:
    static constexpr int kMaxSourceSize = 512;        // cube face texels of the source (the sharpest reflection)
    static constexpr int kPrefilteredSize = 256;      // mip 0 of the pre-filtered cube (or the source's, if smaller)
    static constexpr int kPrefilteredMips = 6;        // 256 .. 8 texels: roughness 0, 0.2, .., 1
    static constexpr int kPrefilterSamples = 256;     // GGX samples per texel (with filtered importance sampling)
    static constexpr int kIrradianceSize = 32;        // face texels of the irradiance cube (bilinear between them)
    static constexpr int kIrradianceSourceSize = 32;  // face texels of the source mip it integrates
    static constexpr int kDfgSize = 64;
    static constexpr int kDfgSamples = 2048;

    // Makes the maps for `map` when it is not the one they were made from (null or empty: none). Runs on the GPU
    // and returns without waiting; the first frame that samples the maps waits for them.
    void sync(ShaderLibrary& shaders, const std::shared_ptr<const FloatImage>& map);
    bool on() const { return bool(source_); }
    // Binds (or unbinds) the maps on their units, for every pass of a frame.
    void bind(bool on) const;
    int prefiltered_mips() const { return prefiltered_mips_; }
    int source_size() const { return source_size_; }
    int prefiltered_size() const { return prefiltered_size_; }  // mip 0's face size
    // Wall time of the last pre-computation (issue to finished, glFinish'ed) in milliseconds; 0 before any.
    double last_build_ms() const { return last_build_ms_; }
    // Bytes on the GPU: map, cubes with their mips, irradiance and the DFG table.
    std::size_t bytes() const;

    // Read back, for tests (they wait for the GPU).
    // Face texels (RGBA float, row t = 0 first) of the irradiance / pi cube, kIrradianceSize^2.
    std::vector<glm::vec4> read_irradiance(int face) const;
    // Face texels (RGBA float, row t = 0 first) of the pre-filtered cube's mip `level`.
    std::vector<glm::vec4> read_prefiltered(int level, int face) const;
    std::vector<glm::vec2> read_dfg() const;  // kDfgSize^2, row = roughness

private:
    void build(ShaderLibrary& shaders, const FloatImage& map);
    void build_dfg(ShaderLibrary& shaders);

    std::shared_ptr<const FloatImage> map_;  // what the maps were made from (kept, so the identity stays valid)
    gl::Texture equirect_, source_, prefiltered_, irradiance_, dfg_;
    int source_size_ = 0, prefiltered_size_ = 0, prefiltered_mips_ = 0;
    double last_build_ms_ = 0.0;
};

}  // namespace lucerna
