#pragma once
// What a frame's plan keeps in GPU memory and moves per frame (lucerna bench's memory report, docs/performance.md):
// the bytes of each target the plan draws into or samples (colour and depth x samples with MSAA, the HDR and
// picture targets, the G-buffer and light accumulation of deferred steps), the light lists of culled modes and the
// shadow maps. Traffic is an estimate from the plan alone, an upper bound of what reaches memory: every step that
// draws writes its whole target once (full-screen steps do; mesh and light-volume steps touch less) and reads every
// texture it samples once, at the picture's size; compute steps count the textures they sample. Caches, compression
// and early depth rejection make real traffic lower on a GPU; the estimate orders the modes, it does not time them.
#include <cstddef>

#include "gl/texture.hpp"
#include "render/frame_plan.hpp"

namespace lucerna {

struct FrameMemory {
    std::size_t color = 0;               // where passes draw (multisampled with MSAA) and the output
    std::size_t depth = 0;               // the depth (-stencil with MSAA) the passes test against, and the output's
    std::size_t post = 0;                // the HDR target and the picture target of a post-process step
    std::size_t gbuffer = 0;             // deferred: albedo, specular, normal (x samples)
    std::size_t light_accumulation = 0;  // deferred light volumes' RGBA32F (one sample; with MSAA its depth-stencil)
    std::size_t light_lists = 0;         // culled modes: cells and index list
    std::size_t shadow_maps = 0;         // the cascades and the local lights' atlas
    std::size_t written = 0, read = 0;   // per frame, estimated (above)
    std::size_t targets() const { return color + depth + post + gbuffer + light_accumulation; }
    std::size_t total() const { return targets() + light_lists + shadow_maps; }
};

class RenderTarget;
class GBuffer;

// The memory of `plan`'s resources as allocated in `target` and `gbuffer`, with the light lists' and shadow maps'
// sizes given (the Renderer's Renderer::memory()).
FrameMemory measure_frame_memory(const FramePlan& plan, const RenderTarget& target, const GBuffer& gbuffer,
                                 std::size_t light_list_bytes, std::size_t shadow_map_bytes);

// Bytes of a texture's storage (level 0 x samples; the formats render targets use, 4 B per texel for others).
std::size_t texture_bytes(const gl::Texture& texture);
std::size_t bytes_per_texel(GLenum format);

}  // namespace lucerna
