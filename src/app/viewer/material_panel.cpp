// The Materials window: per object its render mode, per material set its triangle count, map switches, shading
// controls and texture thumbnails. Edits go straight into the scene's materials and show on the next frame.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

namespace {

const ImVec4 kDimColor(0.7f, 0.7f, 0.7f, 1.0f);
constexpr float kPanelWidth = 300.0f;

void thumbnail(UiContext& ui, const char* label, const std::shared_ptr<const ImageAsset>& image, ColorSpace space) {
    ImGui::BeginGroup();
    const gl::Texture* texture = image ? ui.renderer.resources().texture(*image, space) : nullptr;
    if (texture) {
        const ImTextureID id = reinterpret_cast<ImTextureID>(std::uintptr_t(ui.thumbnails.id_for(*texture)));
        // Images are stored bottom row first: flip v so the thumbnail is upright.
        ImGui::Image(id, ImVec2(64, 64), ImVec2(0, 1), ImVec2(1, 0));
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s %dx%d%s", label, image->image.width, image->image.height,
                              image->loaded ? "" : " (missing: placeholder)");
    } else {
        ImGui::Dummy(ImVec2(64, 64));
    }
    ImGui::TextColored(kDimColor, "%s", label);
    ImGui::EndGroup();
}

// A map switch, greyed out when the material has no such map.
void map_toggle(const char* label, bool* use, bool present) {
    ImGui::BeginDisabled(!present);
    ImGui::Checkbox(label, use);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(present ? "use the %s map" : "no %s map", label);
}

int map_count(const SceneMaterial& m) {
    return int(m.maps.diffuse != nullptr) + int(m.maps.normal != nullptr) + int(m.maps.specular != nullptr);
}

void material_controls(UiContext& ui, SceneMaterial& m) {
    Material& d = m.desc;
    // Room for the longest label on the right of every slider, so none is cut at the panel's edge.
    ImGui::PushItemWidth(-(ImGui::CalcTextSize("occlusion strength").x + ImGui::GetStyle().ItemInnerSpacing.x + 4.0f));
    map_toggle("diffuse", &m.use_diffuse_map, m.maps.diffuse != nullptr);
    ImGui::SameLine();
    map_toggle("normal", &m.use_normal_map, m.maps.normal != nullptr);
    ImGui::SameLine();
    map_toggle("specular", &m.use_specular_map, m.maps.specular != nullptr);
    ImGui::SliderFloat("normal factor", &d.normal_factor, 0.0f, 4.0f, "%.2f");
    ImGui::DragFloat2("uv scale", &d.uv_scale.x, 0.01f, -64.0f, 64.0f, "%.2f");
    ImGui::Checkbox("flip green", &d.flip_green);
    int t = int(m.tangents);
    if (ImGui::Combo("tangents", &t, "derivative\0vertex\0")) m.tangents = TangentMode(t);
    if (d.shading == ShadingModel::MetallicRoughness) {
        // glTF metallic-roughness parameters (the shaders read them from the material record every frame).
        ImGui::SetNextItemWidth(-(ImGui::CalcTextSize("base colour").x + ImGui::GetStyle().ItemInnerSpacing.x + 4.0f));
        ImGui::ColorEdit4("base colour", &d.base_color.x, ImGuiColorEditFlags_Float);
        ImGui::SliderFloat("metallic", &d.metallic, 0.0f, 1.0f, "%.2f");
        ImGui::SliderFloat("roughness", &d.roughness, 0.0f, 1.0f, "%.2f");
        ImGui::SliderFloat("occlusion strength", &d.occlusion_strength, 0.0f, 1.0f, "%.2f");
        ImGui::ColorEdit3("emissive", &d.emission.x, ImGuiColorEditFlags_Float);
        ImGui::SliderFloat("emissive strength", &d.emissive_strength, 0.0f, 100.0f, "%.2f",
                           ImGuiSliderFlags_Logarithmic);
        // KHR_materials_clearcoat (a coat > 0 moves the material to the forward draws in the deferred modes).
        ImGui::SliderFloat("clearcoat", &d.clearcoat, 0.0f, 1.0f, "%.2f");
        if (d.has_clearcoat()) ImGui::SliderFloat("coat roughness", &d.clearcoat_roughness, 0.0f, 1.0f, "%.2f");
        int alpha = int(d.alpha_mode);
        if (ImGui::Combo("alpha mode", &alpha, "opaque\0mask\0blend\0")) d.alpha_mode = AlphaMode(alpha);
        if (d.alpha_mode == AlphaMode::Mask) ImGui::SliderFloat("alpha cutoff", &d.alpha_cutoff, 0.0f, 1.0f, "%.2f");
        ImGui::TextColored(kDimColor, "%s", d.double_sided ? "double-sided" : "single-sided (back faces culled)");
    } else {
        ImGui::SliderFloat("shininess", &d.shininess, 1.0f, 1024.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    }
    ImGui::PopItemWidth();
    thumbnail(ui, "diffuse", m.maps.diffuse, ColorSpace::Srgb);
    ImGui::SameLine();
    thumbnail(ui, "normal", m.maps.normal, ColorSpace::Linear);
    ImGui::SameLine();
    thumbnail(ui, "specular", m.maps.specular, ColorSpace::Linear);
    if (d.shading == ShadingModel::MetallicRoughness) {
        thumbnail(ui, "metal-rough", m.maps.metallic_roughness, ColorSpace::Linear);
        ImGui::SameLine();
        thumbnail(ui, "occlusion", m.maps.occlusion, ColorSpace::Linear);
        ImGui::SameLine();
        thumbnail(ui, "emissive", m.maps.emissive, ColorSpace::Srgb);
        if (m.maps.clearcoat || m.maps.clearcoat_roughness || m.maps.clearcoat_normal) {
            thumbnail(ui, "coat", m.maps.clearcoat, ColorSpace::Linear);
            ImGui::SameLine();
            thumbnail(ui, "coat rough", m.maps.clearcoat_roughness, ColorSpace::Linear);
            ImGui::SameLine();
            thumbnail(ui, "coat normal", m.maps.clearcoat_normal, ColorSpace::Linear);
        }
    }
}

}  // namespace

void draw_material_panel(UiContext& ui) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    // The lower right corner, under the Stats panel: a scrolling list, 40% of the window's height.
    const float height = std::max(160.0f, std::floor(display.y * 0.4f));
    ImGui::SetNextWindowPos(ImVec2(display.x - kPanelWidth - 10, display.y - height - 10), layout_condition(ui));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, height), layout_condition(ui));
    ImGui::Begin("Materials");
    ImGui::PushStyleVar(ImGuiStyleVar_IndentSpacing, 10.0f);  // two levels of tree in a narrow panel
    for (std::size_t o = 0; o < ui.scene.objects.size(); ++o) {
        SceneObject& object = ui.scene.objects[o];
        Mesh& mesh = object.mesh;
        if (!mesh.data) continue;
        ImGui::PushID(int(o));
        if (ImGui::TreeNodeEx("object", o == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0, "%s (%zu sets)",
                              object.name.c_str(), mesh.data->sets.size())) {
            int mode = int(mesh.render_mode);
            ImGui::RadioButton("forward", &mode, int(RenderMode::Forward));
            ImGui::SameLine();
            ImGui::RadioButton("deferred", &mode, int(RenderMode::Deferred));
            mesh.render_mode = RenderMode(mode);
            const std::size_t sets = std::min(mesh.materials.size(), mesh.data->sets.size());
            // The first object's most textured material starts open, so its thumbnails are in view.
            std::size_t richest = 0;
            for (std::size_t s = 1; s < sets; ++s)
                if (map_count(ui.scene.material(object, s)) > map_count(ui.scene.material(object, richest)))
                    richest = s;
            for (std::size_t s = 0; s < sets; ++s) {
                SceneMaterial& m = ui.scene.material(object, s);
                ImGui::PushID(int(s));
                const ImGuiTreeNodeFlags open = o == 0 && s == richest ? ImGuiTreeNodeFlags_DefaultOpen : 0;
                if (ImGui::TreeNodeEx("set", open, "%s: %u triangles", m.desc.name.c_str(),
                                      mesh.data->sets[s].triangle_count())) {
                    material_controls(ui, m);
                    ImGui::TreePop();
                }
                ImGui::PopID();
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    ImGui::PopStyleVar();
    report_panel(ui, "Materials");
    ui.memory.materials_rect =
        ImVec4(ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowWidth(), ImGui::GetWindowHeight());
    ImGui::End();
}

}  // namespace lucerna::viewer
