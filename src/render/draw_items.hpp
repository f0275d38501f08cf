#pragma once
// The one loop that draws meshes, shared by every pass that does: the material (its index and its maps) only when
// it changes, the model matrix only when the object changes, and one draw call per material set.
#include <vector>

#include "gl/program.hpp"
#include "render/frame_context.hpp"

namespace lucerna {

void draw_items(const gl::Program& program, const std::vector<DrawItem>& items, FrameContext& frame);

}  // namespace lucerna
