#pragma once
// The one draw of a full-screen pass (compose, background, tone map, grid legend): a triangle whose vertices
// shaders/fullscreen.vert makes from gl_VertexID. Core profile still wants a vertex array bound, so this owns an
// empty one, made on first use (a GL context is current by then).
#include "gl/vertex_array.hpp"
#include "render/render_settings.hpp"

namespace lucerna {

class FullScreenTriangle {
public:
    void draw(FrameStats& stats);

private:
    gl::VertexArray vao_;
};

}  // namespace lucerna
