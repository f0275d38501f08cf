#pragma once
// The coarse light bins on the GPU (BINDING_LIGHT_GRID_BINS): the frame's point lights binned on the CPU
// (render/light_bins.hpp) and uploaded. The light-cull pass tests a tile against its bin's lights; plain deferred's
// per-sample edge step (compose-edges) loops over its pixel's bin instead of every light.
#include <cstddef>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "gl/buffer.hpp"
#include "render/gpu_layouts.hpp"
#include "render/light_bins.hpp"

namespace lucerna {

// The lights' view-space bounding spheres (centre, radius; a spot's cone gets its smaller sphere), in their order.
void light_view_spheres(std::span<const PointLightGpu> lights, const glm::mat4& view, std::vector<glm::vec4>& out);

class LightBinBuffer {
public:
    // Bins `spheres` (view space, the frame's light order) over a tiles_x x tiles_y grid of tile_size px tiles and
    // uploads them, growing the buffer when they do not fit.
    void update(std::span<const glm::vec4> spheres, const glm::mat4& proj, float near_plane, int tiles_x, int tiles_y,
                int tile_size, int width, int height);
    void bind() const;
    const LightBins& bins() const { return bins_; }

private:
    LightBins bins_;
    gl::Buffer buffer_;
    std::size_t capacity_ = 0;
};

}  // namespace lucerna
