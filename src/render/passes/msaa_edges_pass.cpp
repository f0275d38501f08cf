#include "render/passes/msaa_edges_pass.hpp"

#include <algorithm>

namespace lucerna {

void MsaaEdgesPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program&) {
    if (!query_.id()) query_ = gl::Query(GL_SAMPLES_PASSED);
    samples_ = frame.target.samples();
    query_.begin();
    triangle_.draw(frame.stats);
    query_.end();
    // The next steps test the bits written here while sampling the depth of the same depth-stencil texture.
    glTextureBarrier();
    frame.stats.msaa_edges_counted = true;
}

std::size_t MsaaEdgesPass::marked_pixels() const {
    // Every sample of a marked pixel passes (the triangle covers them all).
    return query_.id() ? std::size_t(query_.result()) / std::size_t(std::max(samples_, 1)) : 0;
}

}  // namespace lucerna
