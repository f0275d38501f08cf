// The Stats overlay: FPS, CPU frame time, GPU time per pass (timer queries, a few frames old so they never
// stall), draw calls, triangles, the frame plan's passes, and a graph of recent frame times.
#include <imgui.h>

#include <algorithm>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

void draw_stats_panel(UiContext& ui) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x - 390, 10), layout_condition(ui));
    ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    const FrameHistory& h = ui.history;
    ImGui::Text("%.1f FPS   frame %.2f ms   CPU %.2f ms", h.fps(), h.frame_ms(), h.cpu_ms());
    double gpu_total = 0.0;
    for (const auto& [pass, ms] : ui.renderer.timer().results()) {
        ImGui::Text("GPU %-12s %7.3f ms", pass.c_str(), ms);
        gpu_total += ms;
    }
    ImGui::Text("GPU %-12s %7.3f ms", "total", gpu_total);
    const FrameStats& s = ui.renderer.stats();
    ImGui::Text("%d draw calls, %zu triangles", s.draw_calls, s.triangles);
    ImGui::Text("%d material, %d program changes", s.material_changes, s.program_changes);
    ImGui::Text("%dx%d", ui.renderer.width(), ui.renderer.height());
    // The passes this frame ran (render/frame_plan.hpp), as `lucerna render --print-plan` prints them in full.
    const FramePlan& plan = ui.renderer.last_plan();
    if (ImGui::CollapsingHeader("frame plan")) {
        const std::vector<std::string> steps = plan_summary(plan);
        for (std::size_t i = 0; i < steps.size(); ++i) ImGui::Text("%zu. %s", i + 1, steps[i].c_str());
        if (steps.empty()) ImGui::TextUnformatted("(nothing to draw)");
    }
    const float* data = h.frame_ms_data();
    const float top = std::max(1.0f, *std::max_element(data, data + FrameHistory::kSize)) * 1.1f;
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "frame ms (max %.1f)", top / 1.1f);
    ImGui::PlotLines("##frames", data, int(FrameHistory::kSize), h.offset(), overlay, 0.0f, top,
                     ImVec2(360, 50));  // a fixed width: -1 means nothing in an auto-sized window
    ImGui::End();
}

}  // namespace lucerna::viewer
