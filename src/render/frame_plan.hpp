#pragma once
// The frame as a plan: plan_frame() turns what is known before any GL work (the settings, which draw lists are
// empty, the point-light count, the scene's shading models) into the ordered list of passes that will run, each
// with its resolved shader variant, pipeline state, target, and the frame resources it samples, reads and writes.
// Every decision about what a mode runs is made in plan_frame (render/frame_plan.cpp) and nowhere else; the
// Renderer binds what each step declares, runs it, and unbinds. `lucerna render --print-plan` prints it.
//
// Adding a pass: a class in render/passes/ whose plan() fills in a PlannedPass, and one line in plan_frame.
#include <string>
#include <vector>

#include "gl/pipeline_state.hpp"
#include "render/render_settings.hpp"
#include "render/shader_library.hpp"

namespace lucerna {

class RenderPass;

// What passes hand each other within a frame. Textures are sampled on the unit bindings.h gives them; the light
// grid is a set of storage buffers at its binding points.
enum class FrameResource {
    Color,              // where passes draw: the multisampled target (MSAA), the HDR target, else the sRGB output
    Depth,              // the one depth buffer every pass tests against
    GBufferAlbedo,      // sampled on UNIT_GBUFFER_ALBEDO
    GBufferSpecular,    // UNIT_GBUFFER_SPECULAR
    GBufferNormal,      // UNIT_GBUFFER_NORMAL
    LightAccumulation,  // deferred point lights, summed (UNIT_LIGHT_ACCUMULATION)
    LightGrid,          // per-tile/cluster light lists (BINDING_LIGHT_GRID*)
    Environment,        // image-based lighting: pre-filtered cube, DFG table, irradiance cube, the map (UNIT_ENV_*)
    Vertices,           // deformed objects' own vertex buffers (skins, morph targets), drawn by every mesh step
    ShadowMap,  // the sun's cascades and the local lights' atlas (UNIT_SHADOW_MAP), drawn first, sampled by shading
    Picture,    // the sRGB picture before anti-aliasing (its own target only with a post-process AA step)
    EdgeMask,   // MSAA: the pixels deferred steps shade per sample, marked in the stencil and listed
                // (BINDING_MSAA_EDGES)
    Output,     // the sRGB image read back or shown (== Color without tone mapping or anti-aliasing)
};
const char* resource_name(FrameResource resource);

// The framebuffer a step draws into (compute steps draw into none).
enum class PassTarget { None, Color, GBuffer, LightAccumulation, Picture, Output };
// The meshes a step draws (from the frame's DrawLists), or what else it issues.
enum class PassDraws {
    None,
    ForwardOpaque,
    DeferredOpaque,
    Transparent,
    AllMeshes,
    LightVolumes,
    FullScreen,
    EdgePoints,  // one point per pixel the MSAA classification listed (an indirect draw)
    Compute,
    Upload  // CPU work and a buffer upload: no program, no target (the oracle's lists)
};

struct PlannedPass {
    RenderPass* pass = nullptr;
    ProgramKey program;  // complete: the shading-model define is in it
    // Depth-only steps: the ALPHA_TEST variant their MASK materials' draws use (empty: none in the frame).
    ProgramKey alpha_test_program;
    gl::PipelineState state;
    PassTarget target = PassTarget::None;
    bool clear_target = false;  // the target's colour attachments are cleared to 0 first
    PassDraws draws = PassDraws::None;
    std::vector<FrameResource> samples;  // bound as textures for the step and unbound after it
    std::vector<FrameResource> reads;    // read otherwise: the depth test, the light grid's buffers
    std::vector<FrameResource> writes;
    std::string note;  // what the step does beyond the above, one line ("" if nothing)
    const char* name() const;
    bool samples_resource(FrameResource r) const;
    bool reads_resource(FrameResource r) const;
};

// The facts a frame is planned from and the decisions derived from them once (plan_frame fills the decisions).
struct FrameFacts {
    RenderSettings settings;
    bool forward_opaque = false, deferred_opaque = false, transparent = false;  // non-empty draw lists
    bool alpha_tested = false;  // some opaque draw has a MASK material (forward or deferred list)
    int point_lights = 0;
    int deform = 0;                       // deformed objects whose pose changed since their vertices were written
    bool environment = false;             // the scene has an environment map (made for the GPU)
    const char* shading_model = nullptr;  // SceneResources::shading_model_define()
    bool clearcoat = false;               // some material has a clearcoat layer (SceneResources::any_clearcoat)
    int shadow_cascades = 0;              // cascades of the shadowed directional light (0: no shadows this frame)
    unsigned shadow_redraw = ~0u;         // the cascades drawn this frame (bit i; the rest kept from earlier frames)
    int shadowed_local_lights = 0;        // point and spot lights with a shadow slot this frame
    int shadow_faces_to_draw = 0;         // their faces the shadow step draws (the rest kept, or out of view)
    int width = 0, height = 0;

    // Decisions.
    bool hdr = false;            // passes draw into the HDR target; a tone-map step makes the picture
    bool fxaa = false;           // an anti-aliasing step filters the picture into the output (final view only)
    bool msaa = false;           // passes draw multisampled (settings.msaa samples); a resolve step makes the picture
    bool depth_prepass = false;  // forward opaque meshes write depth first (asked for, or tiled culling)
    bool cull_lights = false;    // the light-cull compute step runs (a culled mode with point lights)
    bool light_grid = false;     // shading reads the light grid (culled with lights, or a light-grid view)
    // Clustered culling with the opaque depth (a pre-pass for forward meshes): only the clusters covered pixels fall
    // into get lights, bounded by those pixels' depths. Not with transparent meshes (they need the clusters in front
    // of the opaque surfaces) nor MSAA (forward shades a pixel's centre, whose depth no sample stored).
    bool tight_clusters = false;
    bool image_lighting = false;   // the environment lights the shading steps (in place of the flat ambient term)
    bool background_pass = false;  // the environment is drawn behind the opaque geometry
    // The drawing program for these files and defines, with the frame's shading-model define added, and CLEARCOAT
    // for forward.frag when some material has a coat (the only program that draws coated materials: they are
    // forward-only; without a coat in the frame no light loop carries the layer).
    ProgramKey program(std::string vertex, std::string fragment, std::vector<std::string> defines = {}) const;
};

struct FramePlan {
    FrameFacts facts;
    std::vector<PlannedPass> steps;
};

// The passes a frame runs, in order, and what each declares. The passes are the Renderer's (FramePasses below).
struct FramePasses;
FramePlan plan_frame(FrameFacts facts, FramePasses& passes);
// The plan in words, one step per paragraph, for --print-plan and the viewer.
std::string describe_plan(const FramePlan& plan);
// One line per step: "gbuffer (mesh.vert + gbuffer.frag)".
std::vector<std::string> plan_summary(const FramePlan& plan);

}  // namespace lucerna
