#include "render/split_view.hpp"

#include <cstdint>

#include "gl/pipeline_state.hpp"
#include "render/gpu_layouts.hpp"

namespace lucerna {

void SplitView::capture(const RenderTarget& target) {
    const gl::Texture& output = target.framebuffer().color(0);
    if (!a_ || a_.width() != output.width() || a_.height() != output.height()) {
        a_ = gl::Texture({.width = output.width(),
                          .height = output.height(),
                          .internal_format = output.format(),
                          .min_filter = GL_NEAREST,
                          .mag_filter = GL_NEAREST,
                          .wrap = GL_CLAMP_TO_EDGE,
                          .debug_name = "split view: picture A"});
        a_bytes_ = gl::make_opaque_rgba8_view(a_);
    }
    glCopyImageSubData(output.id(), GL_TEXTURE_2D, 0, 0, 0, 0, a_.id(), GL_TEXTURE_2D, 0, 0, 0, 0, output.width(),
                       output.height(), 1);
}

void SplitView::bind(const RenderTarget& b) {
    const gl::Texture& output = b.framebuffer().color(0);
    if (output.id() != b_id_) {  // the renderer re-creates its output on resize
        b_bytes_ = gl::make_opaque_rgba8_view(output);
        b_id_ = output.id();
    }
    glBindTextureUnit(0, a_bytes_.id());
    glBindTextureUnit(1, b_bytes_.id());
}

void SplitView::present(ShaderLibrary& shaders, const RenderTarget& b, float divider, bool difference, float gain) {
    if (!vao_) vao_ = gl::VertexArray::create("split view");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, b.width(), b.height());
    gl::apply({.depth_test = false, .depth_write = false, .srgb_write = false});  // bytes in, bytes out
    const gl::Program& program = shaders.get({.vertex = "fullscreen.vert", .fragment = "split_view.frag"});
    program.use();
    program.set("u_divider", divider * float(b.width()));
    program.set("u_difference", difference ? 1 : 0);
    program.set("u_gain", gain);
    bind(b);
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTextureUnit(0, 0);
    glBindTextureUnit(1, 0);
}

PictureDifference SplitView::measure(ShaderLibrary& shaders, const RenderTarget& b) {
    if (!sums_) sums_ = gl::Buffer(2 * sizeof(std::uint32_t), nullptr, GL_DYNAMIC_STORAGE_BIT, "split view sums");
    const std::uint32_t zero[2] = {0, 0};
    sums_.update(0, sizeof zero, zero);
    const gl::Program& program = shaders.get(ProgramKey::compute_program("picture_diff.comp", {}));
    program.use();
    bind(b);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_PICTURE_DIFF, sums_.id());
    glDispatchCompute(GLuint((b.width() + 15) / 16), GLuint((b.height() + 15) / 16), 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::uint32_t result[2] = {0, 0};
    glGetNamedBufferSubData(sums_.id(), 0, sizeof result, result);
    glBindTextureUnit(0, 0);
    glBindTextureUnit(1, 0);
    const double values = 3.0 * double(b.width()) * double(b.height());
    return {.max = int(result[0]), .mean = values > 0 ? double(result[1]) / values : 0.0};
}

}  // namespace lucerna
