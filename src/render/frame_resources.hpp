#pragma once
// Per-frame GPU data: the frame uniform buffer and the point-light storage buffer (grown by doubling, so a steady
// light count allocates nothing per frame).
#include <vector>

#include "gl/buffer.hpp"
#include "render/gpu_layouts.hpp"

namespace lucerna {

class FrameResources {
public:
    FrameResources();
    void upload(const FrameUniforms& frame, const std::vector<PointLightGpu>& lights);
    void bind() const;

private:
    gl::Buffer frame_ubo_;
    gl::Buffer light_ssbo_;
    std::size_t light_capacity_ = 0;
};

}  // namespace lucerna
