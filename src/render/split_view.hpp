#pragma once
// The viewer's split view: the scene rendered twice per frame with two sets of settings (A: the panel's, B: A with
// its own mode, MSAA and FXAA), shown side by side with a divider, or as the difference |A - B| x gain; the largest and
// mean difference are measured on the GPU every frame (forward vs deferred, MSAA on vs off, any two). app/viewer
// drives it; its GL work lives here, in the render layer, with the rest of the GL calls.
#include "gl/buffer.hpp"
#include "gl/texture.hpp"
#include "gl/texture_view.hpp"
#include "gl/vertex_array.hpp"
#include "render/render_target.hpp"
#include "render/shader_library.hpp"

namespace lucerna {

struct PictureDifference {
    int max = 0;        // largest channel difference, bytes
    double mean = 0.0;  // mean over every pixel's RGB, bytes
};

class SplitView {
public:
    // Keeps a copy of the output just rendered (picture A).
    void capture(const RenderTarget& target);
    // Draws A and the target's output (B) into the window's framebuffer: side by side at `divider` (0..1 of the
    // width) or the difference x gain.
    void present(ShaderLibrary& shaders, const RenderTarget& b, float divider, bool difference, float gain);
    // |A - B| over the picture (waits for the GPU: a few bytes read back).
    PictureDifference measure(ShaderLibrary& shaders, const RenderTarget& b);

private:
    void bind(const RenderTarget& b);
    gl::Texture a_;
    gl::TextureView a_bytes_, b_bytes_;
    GLuint b_id_ = 0;
    gl::Buffer sums_;
    gl::VertexArray vao_;
};

}  // namespace lucerna
