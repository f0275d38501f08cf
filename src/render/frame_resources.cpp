#include "render/frame_resources.hpp"

#include <algorithm>
#include <bit>

namespace lucerna {

FrameResources::FrameResources()
    : frame_ubo_(sizeof(FrameUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT, "frame uniforms") {}

void FrameResources::upload(const FrameUniforms& frame, const std::vector<PointLightGpu>& lights) {
    frame_ubo_.update(0, sizeof(frame), &frame);
    if (lights.size() > light_capacity_ || !light_ssbo_) {
        light_capacity_ = std::max<std::size_t>(64, std::bit_ceil(lights.size()));
        light_ssbo_ =
            gl::Buffer(light_capacity_ * sizeof(PointLightGpu), nullptr, GL_DYNAMIC_STORAGE_BIT, "point lights");
    }
    light_ssbo_.update(0, lights.size() * sizeof(PointLightGpu), lights.data());
}

void FrameResources::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, BINDING_FRAME, frame_ubo_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_POINT_LIGHTS, light_ssbo_.id());
}

}  // namespace lucerna
