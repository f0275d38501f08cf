// The frame plan (render/frame_plan.hpp): which passes each render mode runs, written out here independently of
// plan_frame, and the plan's own consistency: every resource a step samples or reads was written by an earlier step
// (or cleared at the start of the frame), whatever the mode, light count, view and content.
#include "render/frame_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>

#include "render/frame_passes.hpp"
#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "support/gl_fixture.hpp"

namespace lucerna::test {
namespace {

std::vector<std::string> names(const FramePlan& plan) {
    std::vector<std::string> out;
    for (const PlannedPass& step : plan.steps) out.push_back(step.name());
    return out;
}

// What a frame of each mode runs with point lights, for a scene whose meshes the mode draws forward and/or deferred
// (scene modes: both kinds), none of them transparent (clustered modes then cull tight clusters, from the pre-pass's
// depth for forward meshes). Every row of the mode table must be here: a new mode needs its expected plan.
const std::map<std::string, std::vector<std::string>> kExpected{
    {"forward", {"forward"}},
    {"forward-multipass", {"forward"}},
    {"deferred", {"gbuffer", "lights", "compose"}},
    {"tiled-forward", {"depth-prepass", "light-cull", "forward"}},
    {"clustered-forward", {"depth-prepass", "light-cull", "forward"}},
    {"tiled-deferred", {"gbuffer", "light-cull", "compose"}},
    {"clustered-deferred", {"gbuffer", "light-cull", "compose"}},
    {"oracle", {"depth-prepass", "oracle-lists", "forward"}},
    {"scene", {"gbuffer", "lights", "compose", "forward"}},
    {"scene-tiled", {"gbuffer", "depth-prepass", "light-cull", "compose", "forward"}},
    {"scene-clustered", {"gbuffer", "depth-prepass", "light-cull", "compose", "forward"}},
};

FrameFacts facts_for(const RenderModeInfo& mode, int lights, bool transparent = false) {
    FrameFacts f;
    apply_mode(mode, f.settings);
    f.forward_opaque = mode.meshes != ModeOverride::AllDeferred;
    f.deferred_opaque = mode.meshes != ModeOverride::AllForward;
    f.transparent = transparent;
    f.point_lights = lights;
    f.width = 64;
    f.height = 36;
    return f;
}

class FramePlanTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        passes_ = std::make_unique<FramePasses>();  // GL objects: made once the context exists
    }
    void TearDown() override {
        passes_.reset();
        GlTest::TearDown();
    }
    FramePasses& passes() { return *passes_; }
    std::unique_ptr<FramePasses> passes_;
};

TEST_F(FramePlanTest, EveryModeRunsItsPasses) {
    for (const RenderModeInfo& mode : render_modes()) {
        SCOPED_TRACE(mode.name);
        ASSERT_TRUE(kExpected.count(mode.name)) << "no expected plan for mode " << mode.name;
        const std::vector<std::string> expected = kExpected.at(mode.name);
        EXPECT_EQ(names(plan_frame(facts_for(mode, 8), passes())), expected);
        // Transparent materials are drawn last (before tone mapping), forward.
        // Clustered: without tight clusters then (transparent surfaces need those in front of the opaque depth), so
        // forward meshes need no pre-pass.
        std::vector<std::string> with_transparent = expected;
        if (mode.culling == LightCulling::Clustered) std::erase(with_transparent, "depth-prepass");
        with_transparent.push_back("transparent");
        EXPECT_EQ(names(plan_frame(facts_for(mode, 8, true), passes())), with_transparent);
        // Tone mapping ends the frame.
        FrameFacts hdr = facts_for(mode, 8);
        hdr.settings.tonemap = Tonemap::KhronosNeutral;
        std::vector<std::string> with_tonemap = expected;
        with_tonemap.push_back("tonemap");
        EXPECT_EQ(names(plan_frame(hdr, passes())), with_tonemap);
    }
}

// The gridlights view ends with its legend (the heat map's scale over the whole picture), only where there is a grid.
TEST_F(FramePlanTest, GridLightsViewEndsWithItsLegend) {
    for (const RenderModeInfo& mode : render_modes()) {
        SCOPED_TRACE(mode.name);
        FrameFacts f = facts_for(mode, 0);
        f.settings.view = ViewMode::GridLights;
        const std::vector<std::string> steps = names(plan_frame(f, passes()));
        const bool grid = mode.culling != LightCulling::None;
        EXPECT_EQ(!steps.empty() && steps.back() == "legend", grid);
        f.settings.view = ViewMode::Final;
        for (const std::string& step : names(plan_frame(f, passes()))) EXPECT_NE(step, "legend");
    }
}

TEST_F(FramePlanTest, WithoutPointLightsNothingIsCulled) {
    for (const RenderModeInfo& mode : render_modes()) {
        SCOPED_TRACE(mode.name);
        const FramePlan plan = plan_frame(facts_for(mode, 0), passes());
        for (const PlannedPass& step : plan.steps) {
            EXPECT_STRNE(step.name(), "light-cull");
            EXPECT_STRNE(step.name(), "depth-prepass");  // tiled modes need it only for their tile depth ranges
            EXPECT_FALSE(step.reads_resource(FrameResource::LightGrid));
            for (const std::string& define : step.program.defines) EXPECT_NE(define, "LIGHT_GRID");
        }
    }
}

TEST_F(FramePlanTest, CulledShadingReadsTheGridAndTiledTransparencyDoesNot) {
    for (const RenderModeInfo& mode : render_modes()) {
        if (mode.culling == LightCulling::None) continue;
        SCOPED_TRACE(mode.name);
        const FramePlan plan = plan_frame(facts_for(mode, 8, true), passes());
        for (const PlannedPass& step : plan.steps) {
            const std::string name = step.name();
            if (name != "forward" && name != "compose" && name != "transparent") continue;
            // Transparent surfaces may lie in front of a tile's opaque depth range, and the oracle's lists are the
            // opaque surface's: every light there.
            const bool grid = !(name == "transparent" && mode.culling != LightCulling::Clustered);
            EXPECT_EQ(step.reads_resource(FrameResource::LightGrid), grid) << name;
            const auto& d = step.program.defines;
            EXPECT_EQ(std::find(d.begin(), d.end(), "LIGHT_GRID") != d.end(), grid) << name;
        }
    }
}

// Every resource a step samples or reads is written by an earlier step; colour and depth are also cleared at the
// start of the frame (so a forward pass may test depth nobody wrote). The tone map reads the HDR colour.
TEST_F(FramePlanTest, EveryResourceIsWrittenBeforeItIsRead) {
    const ViewMode views[] = {ViewMode::Final, ViewMode::LightCount, ViewMode::GridLights, ViewMode::GridSlices,
                              ViewMode::Normal};
    int plans = 0;
    for (const RenderModeInfo& mode : render_modes())
        for (int lights : {0, 3})
            for (ViewMode view : views)
                for (bool transparent : {false, true})
                    for (bool hdr : {false, true}) {
                        FrameFacts f = facts_for(mode, lights, transparent);
                        f.settings.view = view;
                        if (hdr) f.settings.exposure = 1.0f;
                        if (!view_unavailable(f.settings).empty()) continue;
                        const FramePlan plan = plan_frame(f, passes());
                        ++plans;
                        std::set<FrameResource> written{FrameResource::Color, FrameResource::Depth};
                        for (const PlannedPass& step : plan.steps) {
                            for (const auto* used : {&step.samples, &step.reads})
                                for (FrameResource r : *used)
                                    EXPECT_TRUE(written.count(r))
                                        << mode.name << " lights " << lights << " view " << int(view) << ": "
                                        << step.name() << " uses " << resource_name(r) << " before it is written";
                            written.insert(step.writes.begin(), step.writes.end());
                            // A step never samples what it draws into (no feedback loop) except the depth it only
                            // tests (depth writes off).
                            for (FrameResource r : step.samples)
                                if (std::find(step.writes.begin(), step.writes.end(), r) != step.writes.end())
                                    ADD_FAILURE() << step.name() << " samples and writes " << resource_name(r);
                            if (step.samples_resource(FrameResource::Depth) && step.target != PassTarget::None) {
                                EXPECT_FALSE(step.state.depth_write) << step.name();
                            }
                        }
                    }
    EXPECT_GT(plans, 100);
}

// The plan the renderer reports is the one it ran: the demo in every mode gives these steps, and print-plan's text
// names each of them with its shader files.
TEST_F(FramePlanTest, TheRendererRunsThePlanItDescribes) {
    const Scene demo = make_demo_scene(assets());
    for (const RenderModeInfo& mode : render_modes()) {
        SCOPED_TRACE(mode.name);
        RenderSettings settings;
        apply_mode(mode, settings);
        // Without the shadow cache: with it, planning the frame just drawn again rightly leaves the shadow step out
        // (Shadows.TheCacheDrawsOnlyTheCascadesThatChanged).
        settings.shadows.cache = false;
        render(demo, demo.camera, settings, 64, 36);
        const FramePlan& ran = renderer().last_plan();
        const FramePlan planned = renderer().plan(demo, demo.camera, settings);
        EXPECT_EQ(names(ran), names(planned));
        ASSERT_FALSE(ran.steps.empty());
        const std::string text = describe_plan(ran);
        for (const PlannedPass& step : ran.steps) {
            EXPECT_NE(text.find(std::string(". ") + step.name() + ":"), std::string::npos) << text;
            const std::string file = step.program.compute.empty() ? step.program.fragment : step.program.compute;
            EXPECT_NE(text.find(file), std::string::npos) << text;
        }
        // The demo is Blinn-Phong only: every drawing program carries that define (CPU steps have no program).
        for (const PlannedPass& step : ran.steps)
            if (step.program.compute.empty() && step.draws != PassDraws::Upload &&
                step.name() != std::string("tonemap")) {
                const auto& d = step.program.defines;
                EXPECT_NE(std::find(d.begin(), d.end(), "ONLY_BLINN_PHONG"), d.end()) << step.name();
            }
    }
}

}  // namespace
}  // namespace lucerna::test
