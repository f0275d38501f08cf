#pragma once
// Every pass object a frame can use, owned by the Renderer; plan_frame (render/frame_plan.cpp) picks from them.
#include "render/passes/background_pass.hpp"
#include "render/passes/compose_pass.hpp"
#include "render/passes/deform_pass.hpp"
#include "render/passes/depth_complexity_pass.hpp"
#include "render/passes/depth_prepass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/fxaa_pass.hpp"
#include "render/passes/gbuffer_pass.hpp"
#include "render/passes/grid_legend_pass.hpp"
#include "render/passes/light_cull_pass.hpp"
#include "render/passes/light_volume_pass.hpp"
#include "render/passes/msaa_edges_pass.hpp"
#include "render/passes/multipass_forward_pass.hpp"
#include "render/passes/oracle_lists_pass.hpp"
#include "render/passes/resolve_pass.hpp"
#include "render/passes/shadow_pass.hpp"
#include "render/passes/tonemap_pass.hpp"
#include "render/passes/transparent_pass.hpp"

namespace lucerna {

struct FramePasses {
    DeformPass deform;
    ShadowPass shadows;
    GBufferPass gbuffer;
    DepthPrepass depth_prepass;
    LightCullPass light_cull;
    OracleListsPass oracle_lists;  // the oracle mode's, in place of light_cull
    MsaaEdgesPass msaa_edges;
    LightVolumePass light_volumes;
    ComposePass compose;
    ComposePass compose_edges{true};  // MSAA: the listed pixels, per sample
    ForwardPass forward;
    MultipassForwardPass forward_multipass;
    BackgroundPass background;
    TransparentPass transparent;
    TonemapPass tonemap;
    ResolvePass resolve;
    FxaaPass fxaa;
    GridLegendPass grid_legend;
    DepthComplexityPass depth_complexity;  // not part of a frame: Renderer::count_fragments plans it alone
};

}  // namespace lucerna
