// The Animation section of the main panel (scenes with skins, morph targets or clips): the clip, play/pause
// (also Space), a timeline to scrub, speed and looping. The frame loop advances the time (ViewerApp::animate).
#include <imgui.h>

#include <algorithm>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

void animation_section(UiContext& ui) {
    AnimationSettings& a = ui.state.animation;
    const std::vector<AnimationClip> clips = ui.scene.clips();
    if (clips.empty()) {
        ImGui::TextUnformatted("no clips: skins and morph targets at their rest pose");
        return;
    }
    const char* current = a.clip >= 0 && a.clip < int(clips.size()) ? clips[std::size_t(a.clip)].name.c_str() : "none";
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##clip", current)) {
        if (ImGui::Selectable("none (rest pose)", a.clip < 0)) a.clip = -1;
        for (std::size_t i = 0; i < clips.size(); ++i) {
            ImGui::PushID(int(i));
            const std::string label = clips[i].name + " (" + std::to_string(clips[i].duration).substr(0, 4) + " s)";
            if (ImGui::Selectable(label.c_str(), a.clip == int(i)) && a.clip != int(i)) {
                a.clip = int(i);
                a.time = 0.0f;
            }
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    if (a.clip < 0 || a.clip >= int(clips.size())) return;
    const float duration = clips[std::size_t(a.clip)].duration;
    if (ImGui::Button(a.playing ? "Pause" : "Play", ImVec2(60.0f, 0.0f))) a.playing = !a.playing;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    // Scrubbing pauses, as in a video player: the frame under the slider stays.
    if (ImGui::SliderFloat("##time", &a.time, 0.0f, std::max(duration, 1e-3f), "%.2f s")) a.playing = false;
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("speed", &a.speed, -2.0f, 2.0f, "%.2fx");
    ImGui::SameLine();
    ImGui::Checkbox("loop", &a.loop);
    ImGui::TextDisabled("%zu clip%s; Space plays and pauses", clips.size(), clips.size() == 1 ? "" : "s");
}

}  // namespace lucerna::viewer
