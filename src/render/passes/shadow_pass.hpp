#pragma once
// The shadow step (docs/shadows.md): every opaque mesh, depth only, into each cascade of the shadow map, from the
// shadowed directional light, and into each visible face of the shadowed point and spot lights (a tile of the
// atlas, perspective from the light), before anything is shaded. Slope-scaled polygon offset keeps surfaces at a
// grazing angle to the light from shadowing themselves; the receivers' normal offset (common/shadows.glsl) does the
// rest. MASK materials cast the shadow of what is left of them: their draws go after the others with the ALPHA_TEST
// variant, in each cascade. Each cascade draws only the casters whose bounding sphere can reach what it covers
// (caster_in_cascade): the near cascades are small, so most of a large scene is drawn into one or two; each face only
// those whose sphere reaches its frustum.
#include <span>
#include <vector>

#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"
#include "render/shadow_cascades.hpp"

namespace lucerna {

class ShadowPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.color_mask = {false, false, false, false}};

    const char* name() const override { return "shadows"; }
    PlannedPass plan(const FrameFacts& f) {
        return {.pass = this,
                .program = f.program("mesh.vert", "depth_only.frag", {"SHADOW_CASTER"}),
                .alpha_test_program = f.alpha_tested
                                          ? f.program("mesh.vert", "depth_only.frag", {"SHADOW_CASTER", "ALPHA_TEST"})
                                          : ProgramKey{},
                .state = kState,
                .target = PassTarget::None,  // the shadow map's layers, bound by execute()
                .draws = PassDraws::AllMeshes,
                .writes = {FrameResource::ShadowMap},
                .note = drawn_note(f) +
                        (f.shadow_cascades > 0 ? " of " + std::to_string(f.settings.shadows.resolution) + "^2" : "") +
                        faces_note(f) + ", opaque meshes only" +
                        (f.alpha_tested ? " (MASK materials alpha-tested)" : "")};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    // "; 48 faces of 8 point and spot lights in the atlas" (the faces drawn: the rest are kept or out of view).
    static std::string faces_note(const FrameFacts& f) {
        if (f.shadowed_local_lights == 0) return "";
        return std::string(f.shadow_cascades > 0 ? "; " : "") + std::to_string(f.shadow_faces_to_draw) + " faces of " +
               std::to_string(f.shadowed_local_lights) + " point and spot lights in the atlas";
    }
    // "4 cascades", or "1 of 4 cascades (3 kept from earlier frames)" when the cache keeps some.
    static std::string drawn_note(const FrameFacts& f) {
        if (f.shadow_cascades == 0) return "";
        int drawn = 0;
        for (int i = 0; i < f.shadow_cascades; ++i) drawn += (f.shadow_redraw >> i) & 1u;
        const std::string all = std::to_string(f.shadow_cascades) + " cascades";
        if (drawn == f.shadow_cascades) return all;
        return std::to_string(drawn) + " of " + all + " (" + std::to_string(f.shadow_cascades - drawn) +
               " kept from earlier frames)";
    }
    // The casters of one map into solid_ and masked_ (every opaque draw that `reaches` keeps).
    template <class Reaches>
    void gather(const FrameContext& frame, bool alpha_test, Reaches reaches);
    // Draws solid_ then masked_ with `view_proj` into the bound layer or tile.
    void draw_casters(FrameContext& frame, const PlannedPass& step, const gl::Program& program,
                      const glm::mat4& view_proj);
    const gl::Program* current_ = nullptr;
    const gl::Program* alpha_test_ = nullptr;
    std::vector<DrawItem> solid_, masked_;  // one cascade's casters (kept: no allocation per frame)
};

}  // namespace lucerna
