#include "render/fullscreen_triangle.hpp"

namespace lucerna {

void FullScreenTriangle::draw(FrameStats& stats) {
    if (!vao_) vao_ = gl::VertexArray::create("full-screen triangle");
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++stats.draw_calls;
}

}  // namespace lucerna
