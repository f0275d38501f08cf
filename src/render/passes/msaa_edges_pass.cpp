#include "render/passes/msaa_edges_pass.hpp"

#include <algorithm>
#include <string>

namespace lucerna {

void MsaaEdgesPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    if (!query_.id()) query_ = gl::Query(GL_SAMPLES_PASSED);
    samples_ = frame.target.samples();
    // The driver's sample positions (of the multisampled target, bound for this step) and the least-squares plane
    // fit's matrix over them: z = a x + b y + c from the moments (sum x z, sum y z, sum z).
    glm::mat3 normal_equations(0.0f);
    for (int i = 0; i < std::min(samples_, 8); ++i) {
        glm::vec2 p(0.5f);
        glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), &p.x);
        const std::string name = "u_sample_positions[" + std::to_string(i) + "]";
        program.set(name.c_str(), p);
        const glm::vec3 row(p, 1.0f);
        normal_equations += glm::outerProduct(row, row);
    }
    program.set("u_plane_fit", samples_ >= 4 ? glm::inverse(normal_equations) : glm::mat3(0.0f));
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
