// The Stats overlay: FPS and frame time (from the same numbers), CPU time per frame, per pass its GPU time (timer
// queries, a few frames old so they never stall) beside its CPU wall time (this frame; with "timing: sync" each pass
// is bracketed by glFinish, so it includes the pass's execution), draw calls, triangles, the frame plan's passes, and
// a graph of recent frame times.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <string>
#include <vector>

#include "app/viewer/ui_context.hpp"
#include "gl/limits.hpp"
#include "render/render_modes.hpp"

namespace lucerna::viewer {

namespace {

const ImVec4 kDimColor(0.7f, 0.7f, 0.7f, 1.0f);
const ImVec4 kWarnColor(1.0f, 0.8f, 0.4f, 1.0f);
constexpr float kWidth = 250.0f;  // content width: the panel sizes itself around it

struct PassRow {
    std::string name;
    double gpu_ms = -1.0, cpu_ms = -1.0;  // < 0: no number (yet)
};

std::vector<PassRow> pass_rows(const GpuTimer& timer) {
    std::vector<PassRow> rows;
    auto row = [&rows](const std::string& name) -> PassRow& {
        for (auto& r : rows)
            if (r.name == name) return r;
        return rows.emplace_back(PassRow{name});
    };
    for (const auto& [pass, ms] : timer.cpu_results()) row(pass).cpu_ms = ms;
    for (const auto& [pass, ms] : timer.results()) row(pass).gpu_ms = ms;
    return rows;
}

void cell(double ms) {
    if (ms >= 0.0)
        ImGui::Text("%8.2f", ms);
    else
        ImGui::TextColored(kDimColor, "%8s", "-");
}

}  // namespace

void draw_stats_panel(UiContext& ui) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x - kWidth - 26, 10), layout_condition(ui));
    // It sizes itself to what is open (the split view's section makes it tall); where the Materials panel lies below
    // it in the same columns, it stops 10 px above that panel and scrolls instead of covering it.
    const ImVec4 stats = ui.memory.stats_rect, materials = ui.memory.materials_rect;
    if (stats.z > 0 && materials.z > 0 && stats.x < materials.x + materials.z && materials.x < stats.x + stats.z &&
        materials.y > stats.y)
        ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0),
                                            ImVec2(FLT_MAX, std::max(120.0f, materials.y - 10 - stats.y)));
    ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    const FrameHistory& h = ui.history;
    ImGui::Text("%.1f FPS = %.1f ms per frame", h.fps(), h.mean_frame_ms());
    ImGui::Text("CPU time %.1f ms per frame", h.cpu_ms());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the viewer's work from polling events to the swap (means over about 0.5 s)");

    GpuTimer& timer = ui.renderer.timer();
    const std::vector<PassRow> rows = pass_rows(timer);
    double gpu_total = 0.0, cpu_total = 0.0;
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("GPU ms");
        ImGui::TableSetupColumn("CPU ms");
        ImGui::TableHeadersRow();
        for (const PassRow& r : rows) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(r.name.c_str());
            ImGui::TableNextColumn();
            cell(r.gpu_ms);
            ImGui::TableNextColumn();
            cell(r.cpu_ms);
            gpu_total += std::max(r.gpu_ms, 0.0);
            cpu_total += std::max(r.cpu_ms, 0.0);
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted("total");
        ImGui::TableNextColumn();
        cell(gpu_total);
        ImGui::TableNextColumn();
        cell(cpu_total);
        ImGui::EndTable();
    }
    ImGui::Checkbox("timing: sync", &ui.state.sync_timing);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "glFinish before and after each pass: its CPU time then includes its execution\n"
            "(and the frame stalls twice per pass)");
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + kWidth);
    // Timer queries on llvmpipe cover only the commands' submission: it rasterises when the target is flushed.
    if (!ui.state.sync_timing && !timer.results().empty() && gpu_total < 0.25 * h.mean_frame_ms())
        ImGui::TextColored(kWarnColor,
                           "GPU queries miss work the driver defers (llvmpipe): frame time is the measure, or "
                           "timing: sync for the CPU time per pass");
    else if (ui.state.sync_timing)
        ImGui::TextColored(kDimColor, "sync: CPU time per pass includes its execution; the frame is slower");
    ImGui::PopTextWrapPos();

    const FrameStats& s = ui.renderer.stats();
    ImGui::Text("%d draws, %zu triangles", s.draw_calls, s.triangles);
    ImGui::Text("%d material, %d program changes", s.material_changes, s.program_changes);
    ImGui::Text("%dx%d", ui.renderer.width(), ui.renderer.height());
    // The passes this frame ran (render/frame_plan.hpp), as `lucerna render --print-plan` prints them in full.
    const FramePlan& plan = ui.renderer.last_plan();
    if (ImGui::CollapsingHeader("frame plan")) {
        const std::vector<std::string> steps = plan_summary(plan);
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + kWidth);
        for (std::size_t i = 0; i < steps.size(); ++i) ImGui::TextWrapped("%zu. %s", i + 1, steps[i].c_str());
        ImGui::PopTextWrapPos();
        if (steps.empty()) ImGui::TextUnformatted("(nothing to draw)");
    }
    // Split view (V; B: the difference image): a second picture of the same frame with another mode, MSAA, FXAA.
    SplitSettings& split = ui.state.split;
    if (ImGui::CollapsingHeader("split view (V)", split.on ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
        ImGui::Checkbox("A | B", &split.on);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("A: the main panel's settings, left of the divider (drag it); B: these, right of it");
        ImGui::SameLine();
        ImGui::Checkbox("|A-B| (B)", &split.difference);
        ImGui::SetNextItemWidth(kWidth * 0.5f);
        if (ImGui::BeginCombo("B mode", split.mode_b.c_str())) {
            for (const RenderModeInfo& mode : render_modes())
                if (mode.interactive() && ImGui::Selectable(mode.name.c_str(), mode.name == split.mode_b))
                    split.mode_b = mode.name;
            ImGui::EndCombo();
        }
        static const std::vector<int> offered = gl::msaa_sample_counts();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 3.0f);
        if (ImGui::BeginCombo("B MSAA", (std::to_string(split.msaa_b) + "x").c_str())) {
            for (int n : offered)
                if (ImGui::Selectable((std::to_string(n) + "x").c_str(), n == split.msaa_b)) split.msaa_b = n;
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        ImGui::Checkbox("B FXAA", &split.fxaa_b);
        if (split.difference) {
            ImGui::SetNextItemWidth(kWidth * 0.6f);
            ImGui::SliderFloat("gain", &split.gain, 1.0f, 64.0f, "x%.0f");
        }
        if (split.on) ImGui::Text("|A-B| max %d/255, mean %.3f", split.max_difference, split.mean_difference);
    }
    const float* data = h.frame_ms_data();
    const float top = std::max(1.0f, *std::max_element(data, data + FrameHistory::kSize)) * 1.1f;
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "frame ms (max %.1f)", top / 1.1f);
    ImGui::PlotLines("##frames", data, int(FrameHistory::kSize), h.offset(), overlay, 0.0f, top,
                     ImVec2(kWidth, 40));  // a fixed width: -1 means nothing in an auto-sized window
    report_panel(ui, "Stats");
    ui.memory.stats_rect =
        ImVec4(ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowWidth(), ImGui::GetWindowHeight());
    ImGui::End();
}

}  // namespace lucerna::viewer
