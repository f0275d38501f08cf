#include "render/shadow_frame.hpp"

#include <algorithm>

#include "render/light_shape.hpp"

namespace lucerna {

namespace {
// The receivers' normal offset may push a point in view a little past the view's frustum, into a face whose frustum
// misses it: a face counts as visible when its frustum comes this close to the camera's (a share of the light's
// radius).
constexpr float kVisibleMargin = 0.05f;
}  // namespace

void ShadowFrame::prepare_sun(const ShadowInputs& in, ShadowUniforms& u) {
    const ShadowSettings& s = in.settings.shadows;
    cascades_ = 0;
    // The directional lights in the order frame_uniforms() lists them: the first that casts shadows is the sun.
    int index = 0, shadowed = -1;
    glm::vec3 to_light{0.0f, 1.0f, 0.0f};
    for (const Light& light : in.scene.lights) {
        if (light.type != Light::Type::Directional || index >= kMaxDirectionalLights) continue;
        if (light.default_rig && in.image_lighting) continue;
        if (light.casts_shadows && shadowed < 0 && light.intensity > 0.0f) {
            shadowed = index;
            to_light = light.direction;
        }
        ++index;
    }
    if (shadowed < 0 || glm::length(to_light) <= 0.0f) return;
    const int count = std::clamp(s.cascades, 1, MAX_SHADOW_CASCADES);
    const int resolution = std::clamp(s.resolution, 16, 8192);  // GL 4.5 promises 16384
    cascade_fit_ = fit_cascades(
        in.camera, in.aspect, glm::normalize(to_light), in.scene.bounds(),
        {.count = count, .resolution = resolution, .lambda = s.split_lambda, .max_distance = s.max_distance});
    cascades_ = count;
    for (int i = 0; i < MAX_SHADOW_CASCADES; ++i) {
        const ShadowCascade& c = cascade_fit_[std::size_t(std::min(i, count - 1))];
        u.view_proj[i] = c.view_proj;
        u.splits[i] = c.split_far;
        u.texel[i] = c.texel;
    }
    const int filter = s.filter <= 1 ? 1 : s.filter <= 3 ? 3 : 5;
    u.params = glm::vec4(s.normal_offset, s.depth_bias, std::clamp(s.blend, 0.0f, 0.5f), float(resolution));
    // Fade the last cascade out only where shadows end before the scene does (max_distance or the far plane).
    const bool cut =
        cascade_fit_[std::size_t(count - 1)].split_far < shadow_distance(in.camera, in.scene.bounds(), 0.0f);
    u.info = glm::uvec4(std::uint32_t(count), std::uint32_t(shadowed), std::uint32_t(filter), cut ? 1u : 0u);
}

void ShadowFrame::prepare_local(const ShadowInputs& in, std::span<PointLightGpu> lights, LocalShadowUniforms& u) {
    const ShadowSettings& s = in.settings.shadows;
    const int layer_size = std::clamp(s.resolution, 16, 8192);
    local_ = plan_local_shadows(in.local, in.camera, in.aspect,
                                {.lights = s.local_lights,
                                 .resolution = s.local_resolution,
                                 .layer_size = layer_size,
                                 .max_layers = s.atlas_layers,
                                 .screen_pixels = in.screen_pixels});
    const float to_uv = 1.0f / float(layer_size);
    for (std::size_t f = 0; f < local_.faces.size(); ++f) {
        const ShadowFace& face = local_.faces[f];
        u.face_view_proj[f] = face.view_proj;
        u.face_rect[f] =
            glm::vec4(glm::vec2(face.origin) * to_uv, float(face.size) * to_uv, float(cascades_ + face.layer));
    }
    for (std::size_t slot = 0; slot < local_.lights.size(); ++slot) {
        const ShadowedLight& l = local_.lights[slot];
        u.light[slot] = glm::vec4(float(l.first_face), float(l.faces), l.texel_scale, l.near_plane);
        const int buffer_index = in.local_index[std::size_t(l.light)];
        shadowed_.push_back(buffer_index);
        u.light_index[slot / 4][int(slot % 4)] = std::uint32_t(buffer_index);
        glm::vec4& color = lights[std::size_t(buffer_index)].color;
        color.w = light_shape::ls_pack_falloff(light_shape::ls_falloff(color.w), int(slot));
    }
    const int filter = s.filter <= 1 ? 1 : s.filter <= 3 ? 3 : 5;
    u.params = glm::vec4(s.normal_offset, s.depth_bias, float(filter), float(layer_size));
    u.count = glm::uvec4(std::uint32_t(local_.lights.size()), 0u, 0u, 0u);
}

void ShadowFrame::prepare(const ShadowInputs& in, std::span<PointLightGpu> lights) {
    const ShadowSettings& s = in.settings.shadows;
    ShadowUniforms sun{};
    LocalShadowUniforms& local = local_uniforms_;
    cascades_ = 0;
    cascade_redraw_ = 0;
    local_ = {};
    local.count = glm::uvec4(0u);
    shadowed_.clear();
    face_redraw_.clear();
    face_visible_.clear();
    faces_to_draw_ = faces_hidden_ = 0;
    // Debug views other than the cascades show no lighting; without opaque meshes nothing casts (transparent ones do
    // not), and the plan has no shadow step to draw the map the shaders would read.
    const bool casters = !in.lists.forward_opaque.empty() || !in.lists.deferred_opaque.empty();
    const bool wanted = casters && (in.settings.final_shading() || in.settings.view == ViewMode::Cascades);
    if (s.enabled && wanted) {
        prepare_sun(in, sun);
        if (in.settings.final_shading()) prepare_local(in, lights, local);
    }
    if (any()) {
        map_.ensure(std::clamp(s.resolution, 16, 8192), cascades_, local_.layers);
        // A new texture holds nothing: the generation is part of the key.
        key_ = shadow_casters_key(in.lists, in.casters_version) ^ (map_.generation() * 0x9E3779B97F4A7C15ull);
        const bool all = !s.cache || in.posed;
        if (cascades_ > 0)
            cascade_redraw_ = all ? (1u << cascades_) - 1u : cache_.redraw(cascade_list(), map_.resolution(), key_);
        const std::array<glm::vec4, 6> view = frustum_planes(in.camera.projection(in.aspect) * in.camera.view());
        face_visible_.resize(local_.faces.size());
        for (std::size_t f = 0; f < local_.faces.size(); ++f) {
            const ShadowFace& face = local_.faces[f];
            const float radius = in.local[std::size_t(local_.lights[std::size_t(face.light)].light)].radius;
            face_visible_[f] = face_visible(face, view, kVisibleMargin * radius) ? 1 : 0;
            faces_hidden_ += face_visible_[f] ? 0 : 1;
        }
        if (all)
            face_redraw_ = face_visible_;
        else
            cache_.redraw_faces(local_.faces, face_visible_, key_, face_redraw_);
        for (std::uint8_t r : face_redraw_) faces_to_draw_ += r;
    }
    map_.upload(sun, local, int(local_.faces.size()), int(local_.lights.size()));
    map_.bind_uniforms();
}

void ShadowFrame::frame_done() {
    if (cascades_ > 0) cache_.keep(cascade_list(), map_.resolution(), key_);
    if (any()) cache_.keep_faces(local_.faces, face_visible_, key_);
}

}  // namespace lucerna
