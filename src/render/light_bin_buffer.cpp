#include "render/light_bin_buffer.hpp"

#include <algorithm>

#include "render/light_shape.hpp"

namespace lucerna {

void light_view_spheres(std::span<const PointLightGpu> lights, const glm::mat4& view, std::vector<glm::vec4>& out) {
    out.clear();
    out.reserve(lights.size());
    for (const PointLightGpu& l : lights) {
        const glm::vec4 bounds = ls_bounding_sphere(l.position_radius, l.spot);
        out.emplace_back(glm::vec3(view * glm::vec4(glm::vec3(bounds), 1.0f)), bounds.w);
    }
}

void LightBinBuffer::update(std::span<const glm::vec4> spheres, const glm::mat4& proj, float near_plane, int tiles_x,
                            int tiles_y, int tile_size, int width, int height) {
    bin_lights(spheres, proj, near_plane, tiles_x, tiles_y, tile_size, width, height, bins_);
    const std::size_t bytes = bins_.packed.size() * sizeof(std::uint32_t);
    if (bytes > capacity_ || !buffer_) {
        capacity_ = std::max({bytes, 2 * capacity_, sizeof(std::uint32_t)});
        buffer_ = gl::Buffer(capacity_, nullptr, GL_DYNAMIC_STORAGE_BIT, "light bins");
    }
    buffer_.update(0, bytes, bins_.packed.data());
}

void LightBinBuffer::bind() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHT_GRID_BINS, buffer_.id());
}

}  // namespace lucerna
