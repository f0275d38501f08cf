#include "render/passes/msaa_edges_pass.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

namespace lucerna {

void MsaaEdgesPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    const int samples = frame.target.samples();
    const std::size_t pixels = std::size_t(frame.target.width()) * std::size_t(frame.target.height());
    if (!list_ || list_pixels_ < pixels) {
        list_pixels_ = pixels;
        list_ = gl::Buffer(16 + 4 * pixels, nullptr, GL_DYNAMIC_STORAGE_BIT, "msaa edge pixels");
    }
    const std::uint32_t command[4] = {0, 1, 0, 0};  // no points yet, one instance
    list_.update(0, sizeof command, command);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_MSAA_EDGES, list_.id());
    // The driver's sample positions (of the multisampled target, bound for this step) and the least-squares plane
    // fit's matrix over them: z = a x + b y + c from the moments (sum x z, sum y z, sum z).
    glm::mat3 normal_equations(0.0f);
    for (int i = 0; i < std::min(samples, 8); ++i) {
        glm::vec2 p(0.5f);
        glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), &p.x);
        const std::string name = "u_sample_positions[" + std::to_string(i) + "]";
        program.set(name.c_str(), p);
        const glm::vec3 row(p, 1.0f);
        normal_equations += glm::outerProduct(row, row);
    }
    program.set("u_plane_fit", samples >= 4 ? glm::inverse(normal_equations) : glm::mat3(0.0f));
    triangle_.draw(frame.stats);
    // The next steps test the bits written here while sampling the depth of the same depth-stencil texture, and
    // draw from the list.
    glTextureBarrier();
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    frame.stats.msaa_edges_counted = true;
}

void MsaaEdgesPass::bind_list() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_MSAA_EDGES, list_.id());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, list_.id());
}

std::size_t MsaaEdgesPass::marked_pixels() const {
    if (!list_) return 0;
    std::uint32_t count = 0;
    glGetNamedBufferSubData(list_.id(), 0, sizeof count, &count);
    return count;
}

}  // namespace lucerna
