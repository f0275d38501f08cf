#pragma once
// A frame's shadows (docs/shadows.md), decided before anything is drawn: the sun's cascades (the first directional
// light that casts shadows), the point and spot lights that get a shadow slot (the most important K,
// render/shadow_atlas.hpp), which cascades and faces the shadow step draws (the rest are kept from earlier frames,
// render/shadow_cache.hpp, or out of view), and the uniforms the shaders read. Owns the shadow texture.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "render/draw_list.hpp"
#include "render/gpu_layouts.hpp"
#include "render/render_settings.hpp"
#include "render/shadow_atlas.hpp"
#include "render/shadow_cache.hpp"
#include "render/shadow_cascades.hpp"
#include "render/shadow_map.hpp"
#include "scene/scene.hpp"

namespace lucerna {

struct ShadowInputs {
    const Scene& scene;
    const Camera& camera;
    const RenderSettings& settings;
    float aspect = 1.0f;
    int screen_pixels = 0;              // the picture's width x height (faces are no finer than the light's disc)
    const DrawLists& lists;             // this frame's (opaque draws cast)
    bool image_lighting = false;        // the environment lights the frame (the default rig's lights are left out)
    std::uint64_t casters_version = 0;  // SceneResources::version() + shader reloads
    bool posed = false;                 // a skin or morph is written this frame: every map again
    std::span<const LocalShadowLight> local;  // the frame's point and spot lights that cast shadows ...
    std::span<const int> local_index;         // ... and their index in the point-light buffer
};

class ShadowFrame {
public:
    // Decides this frame's shadows and uploads their uniforms; writes each shadowed light's slot into its record's
    // color.w (common/light_shape.h) in `lights` (the point-light buffer, not yet uploaded).
    void prepare(const ShadowInputs& in, std::span<PointLightGpu> lights);
    // After the frame ran: the layers hold what prepare() planned (the shadow step drew what the cache lacked).
    void frame_done();

    ShadowMap& map() { return map_; }
    const ShadowMap& map() const { return map_; }
    int cascades() const { return cascades_; }
    std::span<const ShadowCascade> cascade_list() const {
        return std::span<const ShadowCascade>(cascade_fit_.data(), std::size_t(cascades_));
    }
    unsigned cascade_redraw() const { return cascade_redraw_; }
    const LocalShadowPlan& local() const { return local_; }
    std::span<const std::uint8_t> face_redraw() const { return face_redraw_; }
    int faces_to_draw() const { return faces_to_draw_; }
    int faces_hidden() const { return faces_hidden_; }
    // The point-light buffer indices of this frame's shadowed lights, most important first (tests: every mode
    // chooses the same).
    const std::vector<int>& shadowed_local_lights() const { return shadowed_; }
    bool any() const { return cascades_ > 0 || !local_.lights.empty(); }

private:
    void prepare_sun(const ShadowInputs& in, ShadowUniforms& u);
    void prepare_local(const ShadowInputs& in, std::span<PointLightGpu> lights, LocalShadowUniforms& u);

    ShadowMap map_;
    ShadowCache cache_;
    std::array<ShadowCascade, MAX_SHADOW_CASCADES> cascade_fit_{};
    int cascades_ = 0;
    unsigned cascade_redraw_ = 0;
    std::uint64_t key_ = 0;  // this frame's casters and texture (shadow_casters_key with the map's generation)
    LocalShadowPlan local_;
    std::vector<std::uint8_t> face_redraw_, face_visible_;
    int faces_to_draw_ = 0, faces_hidden_ = 0;
    std::vector<int> shadowed_;
    LocalShadowUniforms local_uniforms_{};  // only the rows in use are uploaded and read
};

}  // namespace lucerna
