// How much of the window the panels cover and whether any item reaches past a panel's right edge (a cut-off label):
// the scripted run's "ui:" line, which the tests read.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

void report_panel(UiContext& ui, const char* name) {
    const ImGuiWindow* w = ImGui::GetCurrentWindow();
    PanelRect r{name, w->Pos.x, w->Pos.y, w->Size.x, w->Size.y, 0.0f};
    // Collapsed panels show only their title bar; nothing inside can be cut off then.
    if (!w->Collapsed) r.overflow = std::max(0.0f, w->DC.CursorMaxPos.x - w->InnerClipRect.Max.x);
    if (w->Collapsed) r.height = w->TitleBarHeight();
    ui.panels.push_back(r);
}

std::string panel_report(const std::vector<PanelRect>& panels, int width, int height) {
    std::vector<unsigned char> covered(std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0)), 0);
    std::string sizes, cut;
    char text[160];
    for (const PanelRect& p : panels) {
        const int x0 = std::clamp(int(std::floor(p.x)), 0, width),
                  x1 = std::clamp(int(std::ceil(p.x + p.width)), 0, width);
        const int y0 = std::clamp(int(std::floor(p.y)), 0, height),
                  y1 = std::clamp(int(std::ceil(p.y + p.height)), 0, height);
        for (int y = y0; y < y1; ++y) std::fill_n(covered.begin() + std::ptrdiff_t(y) * width + x0, x1 - x0, 1);
        std::snprintf(text, sizeof text, "%s%s %.0fx%.0f", sizes.empty() ? "" : ", ", p.name.c_str(), p.width,
                      p.height);
        sizes += text;
        if (p.overflow > 0.5f) {
            std::snprintf(text, sizeof text, "%s%s by %.0f px", cut.empty() ? "" : ", ", p.name.c_str(), p.overflow);
            cut += text;
        }
    }
    std::string overlaps;
    for (std::size_t i = 0; i < panels.size(); ++i)
        for (std::size_t j = i + 1; j < panels.size(); ++j) {
            const PanelRect &a = panels[i], &b = panels[j];
            const float w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
            const float h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
            if (w < 0.5f || h < 0.5f) continue;
            std::snprintf(text, sizeof text, "%s%s/%s %.0fx%.0f", overlaps.empty() ? "" : ", ", a.name.c_str(),
                          b.name.c_str(), w, h);
            overlaps += text;
        }
    const double share =
        covered.empty() ? 0.0 : double(std::count(covered.begin(), covered.end(), 1)) / double(covered.size());
    std::snprintf(text, sizeof text, "panels cover %.1f%% of %dx%d (", 100.0 * share, width, height);
    return text + sizes + "); cut off: " + (cut.empty() ? "none" : cut) +
           "; overlaps: " + (overlaps.empty() ? "none" : overlaps);
}

}  // namespace lucerna::viewer
