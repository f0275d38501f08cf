#pragma once
// The `oracle` mode's light lists (docs/light-culling.md): instead of a culling dispatch, the exact lights of every
// pixel (render/pixel_light_lists.hpp), built on the CPU from the opaque depth just drawn and uploaded as a light
// grid of 1-pixel tiles, so that the forward pass shades each pixel with exactly the lights that reach it: the cost
// of perfect culling, which the bench sets the culled modes against. Not a technique for real frames: it reads the
// depth back (a stall) and builds the lists on the CPU, which it does again only when the size, camera, lights or
// geometry changed (a bench frame reuses the lists its checked frame built; the time of that is not timed GPU work).
#include <cstdint>

#include "gl/buffer.hpp"
#include "render/light_grid.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class OracleListsPass : public RenderPass {
public:
    const char* name() const override { return "oracle-lists"; }
    PlannedPass plan(const FrameFacts&) {
        return {.pass = this,
                .draws = PassDraws::Upload,
                .reads = {FrameResource::Depth},
                .writes = {FrameResource::LightGrid},
                .note =
                    "exact per-pixel lists from the depth read back, built on the CPU when the camera, lights or "
                    "geometry changed (1-pixel tiles)"};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
    // Binds the lists (uniforms, cells, indices) for a pass that shades from them.
    void bind_lists() const;
    std::size_t list_bytes() const { return cells_.size() + indices_.size(); }
    // light_list_* statistics of the lists last built (entries, capacity = entries, longest list).
    void fill_stats(FrameStats& stats) const;
    // The lights each covered pixel loops over, averaged: exactly those that reach it.
    double mean_list_per_pixel() const { return covered_ ? double(entries_) / double(covered_) : 0.0; }
    // Times the lists were built (tests: a repeated frame builds none).
    int builds() const { return builds_; }

private:
    gl::Buffer uniforms_, cells_, indices_;
    std::uint64_t key_ = 0;
    bool built_ = false;
    std::size_t entries_ = 0, covered_ = 0;
    int max_count_ = 0;
    int builds_ = 0;
};

}  // namespace lucerna
