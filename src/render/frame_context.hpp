#pragma once
// Everything a pass may use while the frame runs: programs, the scene's GPU resources, the frame's draw lists and
// settings, the targets, and the counters it adds to. Passes take only this.
#include <span>

#include "render/draw_list.hpp"
#include "render/gbuffer.hpp"
#include "render/gpu_layouts.hpp"
#include "render/render_settings.hpp"
#include "render/render_target.hpp"
#include "render/scene_resources.hpp"
#include "render/shader_library.hpp"
#include "render/shadow_frame.hpp"

namespace lucerna {

struct FrameContext {
    ShaderLibrary& shaders;
    const SceneResources& resources;
    MeshDeformer& deformer;  // the resources' skinned and morphed objects (the deform step writes them)
    const DrawLists& lists;
    const RenderSettings& settings;
    const RenderTarget& target;
    GBuffer& gbuffer;
    FrameStats& stats;
    int point_lights = 0;
    std::span<const PointLightGpu> lights;  // the frame's point lights, as uploaded (light culling)
    glm::mat4 view{1.0f}, proj{1.0f};       // the camera's (light culling)
    float near_plane = 0.05f, far_plane = 100.0f;
    int environment_mips = 0;  // pre-filtered mips of the environment (0: none)
    ShadowFrame& shadows;      // this frame's cascades and shadowed lights (the shadow step draws what they lack)

    // Looks a program up (building it on first use), makes it current and counts the change. The key is complete
    // (the plan added the frame's shading-model define, FrameFacts::program).
    const gl::Program& use_program(const ProgramKey& key) {
        const gl::Program& program = shaders.get(key);
        program.use();
        ++stats.program_changes;
        return program;
    }
};

}  // namespace lucerna
