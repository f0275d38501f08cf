#include "render/frame_plan.hpp"

#include <algorithm>
#include <sstream>

#include "render/frame_passes.hpp"

namespace lucerna {

const char* resource_name(FrameResource resource) {
    switch (resource) {
        case FrameResource::Color:
            return "color";
        case FrameResource::Depth:
            return "depth";
        case FrameResource::GBufferAlbedo:
            return "gbuffer.albedo";
        case FrameResource::GBufferSpecular:
            return "gbuffer.specular";
        case FrameResource::GBufferNormal:
            return "gbuffer.normal";
        case FrameResource::LightAccumulation:
            return "light-accumulation";
        case FrameResource::LightGrid:
            return "light-grid";
        case FrameResource::Environment:
            return "environment";
        case FrameResource::Picture:
            return "picture";
        case FrameResource::EdgeMask:
            return "msaa-edge-mask";
        case FrameResource::Output:
            return "output";
        case FrameResource::Vertices:
            return "deformed-vertices";
        case FrameResource::ShadowMap:
            return "shadow-map";
    }
    return "?";
}

const char* PlannedPass::name() const {
    return pass->name();
}

bool PlannedPass::samples_resource(FrameResource r) const {
    return std::find(samples.begin(), samples.end(), r) != samples.end();
}

bool PlannedPass::reads_resource(FrameResource r) const {
    return std::find(reads.begin(), reads.end(), r) != reads.end();
}

ProgramKey FrameFacts::program(std::string vertex, std::string fragment, std::vector<std::string> defines) const {
    if (shading_model) defines.emplace_back(shading_model);
    if (clearcoat && fragment == "forward.frag") defines.emplace_back("CLEARCOAT");
    return {.vertex = std::move(vertex), .fragment = std::move(fragment), .defines = std::move(defines)};
}

namespace {
bool grid_view(ViewMode view) {
    return view == ViewMode::GridLights || view == ViewMode::GridSlices;
}
}  // namespace

FramePlan plan_frame(FrameFacts f, FramePasses& passes) {
    const RenderSettings& s = f.settings;
    const bool culled = s.culling != LightCulling::None;
    f.hdr = s.hdr();
    f.fxaa = s.fxaa();
    f.msaa = s.multisampled();
    // Without point lights a culled mode shades like its plain form, except that the light-grid views still show
    // the (empty) lists, culled in this frame like any other.
    f.light_grid = culled && (f.point_lights > 0 || grid_view(s.view));
    f.cull_lights = f.light_grid && (f.forward_opaque || f.deferred_opaque || f.transparent);
    f.image_lighting = f.environment && s.environment_lighting;
    f.background_pass = f.environment && s.background == Background::Environment && s.view == ViewMode::Final;

    // Tiled culling takes its tile depth ranges from the opaque depth, so forward meshes get a pre-pass; without
    // point lights there is nothing to cull and none is needed.
    f.tight_clusters = s.culling == LightCulling::Clustered && f.light_grid && !f.transparent && !f.msaa;
    // The oracle's per-pixel lists and tight clusters are built from that depth too.
    const bool needs_depth = s.culling == LightCulling::Tiled || s.culling == LightCulling::Oracle || f.tight_clusters;
    f.depth_prepass = f.forward_opaque && (s.depth_prepass || (needs_depth && f.light_grid));
    FramePlan plan{.facts = f, .steps = {}};
    auto add = [&](PlannedPass step) { plan.steps.push_back(std::move(step)); };
    // Skinned and morphed vertices before anything draws them.
    if (f.deform > 0) add(passes.deform.plan(f));
    // Shadow maps before anything is shaded (opaque meshes cast, every shading step samples them); no step when every
    // cascade and face holds this frame's map already (the shadow cache: nothing moved).
    const bool shadows =
        (f.shadow_cascades > 0 || f.shadowed_local_lights > 0) && (f.forward_opaque || f.deferred_opaque);
    const unsigned all_cascades = (1u << f.shadow_cascades) - 1u;
    if (shadows && ((f.shadow_redraw & all_cascades) != 0 || f.shadow_faces_to_draw > 0)) add(passes.shadows.plan(f));
    // Deferred meshes first: they fill the depth buffer that forward and transparent meshes then test against.
    if (f.deferred_opaque) add(passes.gbuffer.plan(f));
    // MSAA: which deferred pixels are shaded per sample, decided from the G-buffer alone (before forward meshes add
    // their depth).
    if (f.deferred_opaque && f.msaa) add(passes.msaa_edges.plan(f));
    // The pre-pass and light culling follow: tiled culling reads the whole opaque depth.
    if (f.depth_prepass) add(passes.depth_prepass.plan(f));
    if (f.cull_lights) add(s.culling == LightCulling::Oracle ? passes.oracle_lists.plan(f) : passes.light_cull.plan(f));
    // Plain deferred adds point lights with light volumes; culled deferred loops over the lists in compose.
    // With MSAA, compose runs twice: once per pixel where the samples agree, then per sample at the listed pixels.
    if (f.deferred_opaque && !f.light_grid) add(passes.light_volumes.plan(f));
    if (f.deferred_opaque) add(passes.compose.plan(f));
    if (f.deferred_opaque && f.msaa) add(passes.compose_edges.plan(f));
    if (f.forward_opaque) add(s.forward_multipass ? passes.forward_multipass.plan(f) : passes.forward.plan(f));
    // The background after the opaque meshes (it fills only what they left) and before transparent ones blend.
    if (f.background_pass) add(passes.background.plan(f));
    if (f.transparent) add(passes.transparent.plan(f));
    // Shading steps read the environment (bound for the whole frame: no pass writes it).
    if (f.image_lighting)
        for (PlannedPass& step : plan.steps)
            if (step.pass == &passes.compose || step.pass == &passes.compose_edges || step.pass == &passes.forward ||
                step.pass == &passes.forward_multipass || step.pass == &passes.transparent)
                step.reads.push_back(FrameResource::Environment);
    if (shadows)
        for (PlannedPass& step : plan.steps)
            if (step.pass == &passes.compose || step.pass == &passes.compose_edges ||
                step.pass == &passes.light_volumes || step.pass == &passes.forward ||
                step.pass == &passes.forward_multipass || step.pass == &passes.transparent)
                step.samples.push_back(FrameResource::ShadowMap);
    // The multisampled colour resolved (tone mapped per sample), or the HDR colour tone mapped.
    if (f.msaa)
        add(passes.resolve.plan(f));
    else if (f.hdr)
        add(passes.tonemap.plan(f));
    // Anti-aliasing filters the finished picture (tone mapped, transparent meshes in) into the output.
    if (f.fxaa) add(passes.fxaa.plan(f));
    // The heat map's scale, over everything (debug views never tone map).
    if (f.light_grid && s.view == ViewMode::GridLights) add(passes.grid_legend.plan(f));
    return plan;
}

namespace {
std::string target_name(PassTarget target, const FrameFacts& f) {
    const bool hdr = f.hdr;
    const std::string samples = f.msaa ? ", " + std::to_string(f.settings.msaa) + " samples" : "";
    switch (target) {
        case PassTarget::None:
            return "none";
        case PassTarget::Color:
            return std::string(hdr ? "color (RGBA16F, HDR" : "color (sRGB8") + samples + ")";
        case PassTarget::GBuffer:
            return "g-buffer" + (f.msaa ? " (" + samples.substr(2) + ")" : std::string());
        case PassTarget::LightAccumulation:
            return std::string("light accumulation (RGBA32F") + (f.msaa ? ", one sample" : "") + ")";
        case PassTarget::Picture:
            return "picture (sRGB8)";
        case PassTarget::Output:
            return "output (sRGB8)";
    }
    return "?";
}

const char* draws_name(PassDraws draws) {
    switch (draws) {
        case PassDraws::None:
            return "nothing";
        case PassDraws::ForwardOpaque:
            return "forward opaque meshes";
        case PassDraws::DeferredOpaque:
            return "deferred opaque meshes";
        case PassDraws::Transparent:
            return "transparent meshes, back to front";
        case PassDraws::AllMeshes:
            return "every mesh";
        case PassDraws::LightVolumes:
            return "one light volume per point light (instanced)";
        case PassDraws::FullScreen:
            return "one full-screen triangle";
        case PassDraws::EdgePoints:
            return "one point per listed pixel (indirect)";
        case PassDraws::Compute:
            return "compute work";
        case PassDraws::Upload:
            return "nothing (CPU work)";
    }
    return "?";
}

const char* depth_func_name(GLenum func) {
    switch (func) {
        case GL_LESS:
            return "LESS";
        case GL_LEQUAL:
            return "LEQUAL";
        case GL_EQUAL:
            return "EQUAL";
        case GL_GREATER:
            return "GREATER";
        case GL_GEQUAL:
            return "GEQUAL";
        case GL_ALWAYS:
            return "ALWAYS";
    }
    return "?";
}

std::string describe_state(const gl::PipelineState& s) {
    std::ostringstream out;
    if (s.depth_test)
        out << "depth " << depth_func_name(s.depth_func) << (s.depth_write ? " write" : " read-only");
    else
        out << "no depth test" << (s.depth_write ? ", depth write" : "");
    if (s.depth_clamp) out << ", depth clamp";
    if (s.blend == gl::Blend::Alpha) out << ", alpha blend";
    if (s.blend == gl::Blend::Additive) out << ", additive";
    if (s.cull == gl::Cull::Back) out << ", cull back";
    if (s.cull == gl::Cull::Front) out << ", cull front";
    if (s.alpha_to_coverage) out << ", alpha to coverage";
    if (s.stencil == gl::Stencil::Mark) out << ", stencil: marks the pixels drawn";
    if (s.stencil == gl::Stencil::Marked) out << ", stencil: marked pixels only";
    if (s.stencil == gl::Stencil::Unmarked) out << ", stencil: unmarked pixels only";
    const gl::ColorMask m = s.color_mask;
    if (!m.r && !m.g && !m.b && !m.a)
        out << ", no colour";
    else if (!m.a)
        out << ", colour rgb";
    return out.str();
}

std::string describe_program(const ProgramKey& key) {
    if (key == ProgramKey{}) return "no program (CPU)";
    std::string text = key.compute.empty() ? key.vertex + " + " + key.fragment : key.compute;
    if (!key.defines.empty()) {
        text += " [";
        for (std::size_t i = 0; i < key.defines.size(); ++i) text += (i ? " " : "") + key.defines[i];
        text += "]";
    }
    return text;
}

const char* background_name(const FrameFacts& f) {
    if (f.settings.background == Background::Transparent) return "transparent (alpha 0)";
    return f.background_pass ? "the background colour (the environment pass covers it)" : "the background colour";
}

std::string list(const std::vector<FrameResource>& resources) {
    std::string text;
    for (FrameResource r : resources) text += (text.empty() ? "" : ", ") + std::string(resource_name(r));
    return text;
}
}  // namespace

std::string describe_plan(const FramePlan& plan) {
    const FrameFacts& f = plan.facts;
    std::ostringstream out;
    out << "frame plan: " << f.width << "x" << f.height << ", " << f.point_lights << " point light"
        << (f.point_lights == 1 ? "" : "s") << ", meshes:" << (f.forward_opaque ? " forward" : "")
        << (f.deferred_opaque ? " deferred" : "") << (f.transparent ? " transparent" : "")
        << (f.forward_opaque || f.deferred_opaque || f.transparent ? "" : " none") << "\n";
    if (f.image_lighting)
        out << "  environment: image-based lighting in every shading step (pre-filtered cube, DFG table, SH "
               "irradiance; bound for the whole frame)\n";
    const char* clear_to = background_name(f);
    out << "  0. clear: " << target_name(PassTarget::Color, f) << " to " << clear_to << ", depth to 1"
        << (f.msaa ? ", stencil to 0" : "") << "\n";
    int index = 1;
    for (const PlannedPass& step : plan.steps) {
        out << "  " << index++ << ". " << step.name() << ": " << describe_program(step.program) << "\n";
        if (!step.alpha_test_program.fragment.empty())
            out << "     MASK materials' draws: " << describe_program(step.alpha_test_program) << "\n";
        if (step.draws == PassDraws::Compute)
            out << "     dispatches compute work (no target, no raster state)\n";
        else if (step.draws == PassDraws::Upload)
            out << "     works on the CPU and uploads buffers (no GPU work of its own)\n";
        else
            out << "     draws " << draws_name(step.draws) << " into " << target_name(step.target, f)
                << (step.clear_target ? " (cleared)" : "") << "; " << describe_state(step.state) << "\n";
        if (!step.samples.empty()) out << "     samples " << list(step.samples) << "\n";
        if (!step.reads.empty()) out << "     reads " << list(step.reads) << "\n";
        if (!step.writes.empty()) out << "     writes " << list(step.writes) << "\n";
        if (!step.note.empty()) out << "     " << step.note << "\n";
    }
    if (plan.steps.empty()) out << "  (nothing else: no meshes to draw)\n";
    return out.str();
}

std::vector<std::string> plan_summary(const FramePlan& plan) {
    std::vector<std::string> lines;
    for (const PlannedPass& step : plan.steps)
        lines.push_back(std::string(step.name()) + " (" + describe_program(step.program) + ")");
    return lines;
}

}  // namespace lucerna
