#include "render/shadow_cascades.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace lucerna {

std::array<float, MAX_SHADOW_CASCADES> cascade_splits(float near_plane, float far_plane, int count, float lambda) {
    std::array<float, MAX_SHADOW_CASCADES> splits{};
    count = std::clamp(count, 1, MAX_SHADOW_CASCADES);
    near_plane = std::max(near_plane, 1e-4f);
    far_plane = std::max(far_plane, near_plane * 1.001f);
    for (int i = 0; i < count; ++i) {
        const float t = float(i + 1) / float(count);
        const float log_split = near_plane * std::pow(far_plane / near_plane, t);
        const float uniform_split = near_plane + (far_plane - near_plane) * t;
        splits[std::size_t(i)] = lambda * log_split + (1.0f - lambda) * uniform_split;
    }
    splits[std::size_t(count - 1)] = far_plane;
    for (int i = count; i < MAX_SHADOW_CASCADES; ++i) splits[std::size_t(i)] = far_plane;
    return splits;
}

namespace {
// The nearest and farthest corners of the scene's box along the view direction.
glm::vec2 scene_depth_range(const Camera& camera, const Bounds& scene) {
    const glm::vec3 forward = camera.forward();
    glm::vec2 range(std::numeric_limits<float>::max(), 0.0f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? scene.max.x : scene.min.x, (i & 2) ? scene.max.y : scene.min.y,
                               (i & 4) ? scene.max.z : scene.min.z);
        const float d = glm::dot(corner - camera.eye, forward);
        range = glm::vec2(std::min(range.x, d), std::max(range.y, d));
    }
    return range;
}

// Distances on a grid of 2^(1/8) steps (9%): a camera that moves a little keeps its splits, and so its cascades' sizes
// (the snapping below then keeps the map steady), until a distance crosses a step.
float grid_up(float d) {
    return std::exp2(std::ceil(std::log2(d) * 8.0f) / 8.0f);
}
float grid_down(float d) {
    return std::exp2(std::floor(std::log2(d) * 8.0f) / 8.0f);
}
}  // namespace

float shadow_distance(const Camera& camera, const Bounds& scene, float max_distance) {
    // Beyond the scene's far end (on the grid): a surface on the bounds (a floor's far edge) is inside the last
    // cascade.
    float d = std::clamp(grid_up(std::max(scene_depth_range(camera, scene).y * 1.01f, 1e-4f)), camera.near_plane * 2.0f,
                         camera.far_plane);
    if (max_distance > 0.0f) d = std::min(d, std::max(max_distance, camera.near_plane * 2.0f));
    return d;
}

float shadow_start(const Camera& camera, const Bounds& scene, float shadow_far) {
    const float nearest = scene_depth_range(camera, scene).x;
    return std::clamp(nearest > camera.near_plane ? grid_down(nearest) : camera.near_plane, camera.near_plane,
                      shadow_far * 0.5f);
}

namespace {

// The bounding sphere of the frustum slice between view distances n and f: on the view axis at distance c, radius r.
// For a perspective slice with corners at (d tan_x, d tan_y, d), k^2 = tan_x^2 + tan_y^2, the sphere through the
// near and far corners has c = (n + f)(1 + k^2) / 2 (at most f, where the far rectangle's circle is enough).
void slice_sphere(const Camera& camera, float aspect, float n, float f, float& c, float& r) {
    if (camera.orthographic) {
        const float h = camera.ortho_half_height, w = h * aspect;
        c = 0.5f * (n + f);
        r = std::sqrt(0.25f * (f - n) * (f - n) + w * w + h * h);
        return;
    }
    const float ty = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f), tx = ty * aspect;
    const float k2 = tx * tx + ty * ty;
    c = std::min(0.5f * (n + f) * (1.0f + k2), f);
    r = std::sqrt((f - c) * (f - c) + f * f * k2);
}

}  // namespace

std::array<ShadowCascade, MAX_SHADOW_CASCADES> fit_cascades(const Camera& camera, float aspect, glm::vec3 to_light,
                                                            const Bounds& scene, const CascadeSetup& setup) {
    std::array<ShadowCascade, MAX_SHADOW_CASCADES> out{};
    const int count = std::clamp(setup.count, 1, MAX_SHADOW_CASCADES);
    const float far_plane = shadow_distance(camera, scene, setup.max_distance);
    // The splits start where the scene does (a camera outside it wastes no cascade on empty space before it).
    const float start = shadow_start(camera, scene, far_plane);
    const auto splits = cascade_splits(start, far_plane, count, setup.lambda);
    const glm::vec3 L = glm::normalize(to_light);
    // The light's rotation (no translation: snapping works in these coordinates): looking along -L.
    const glm::vec3 up = std::abs(L.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::mat4 light_rotation = glm::lookAt(glm::vec3(0.0f), -L, up);
    const glm::vec3 scene_centre = glm::vec3(light_rotation * glm::vec4(scene.center(), 1.0f));
    const float scene_radius = std::max(scene.radius(), 1e-3f);
    const glm::vec3 forward = camera.forward();
    float near_split = camera.near_plane;  // the first cascade covers everything before the start too
    for (int i = 0; i < count; ++i) {
        ShadowCascade& cascade = out[std::size_t(i)];
        const float far_split = splits[std::size_t(i)];
        float c = 0.0f, r = 0.0f;
        slice_sphere(camera, aspect, near_split, far_split, c, r);
        const float resolution = float(std::max(setup.resolution, 1));
        const float texel = 2.0f * r / resolution;
        glm::vec3 centre = glm::vec3(light_rotation * glm::vec4(camera.eye + forward * c, 1.0f));
        centre.x = std::floor(centre.x / texel) * texel;  // whole texels: a moving camera moves the map by texels
        centre.y = std::floor(centre.y / texel) * texel;
        // Light space looks down -z: larger z is nearer the light. From the scene's light-side extent (casters) to
        // the far side of the slice's sphere (receivers), rounded outwards to whole texels as well, so that a camera
        // moved by less than a texel keeps the whole projection (and the shadow cache the layer it drew).
        const float z_near = std::max(std::ceil((centre.z + r) / texel) * texel, scene_centre.z + scene_radius);
        const float z_far = std::floor((centre.z - r) / texel) * texel;
        const glm::mat4 proj = glm::ortho(centre.x - r, centre.x + r, centre.y - r, centre.y + r, -z_near, -z_far);
        cascade.view_proj = proj * light_rotation;
        cascade.split_near = near_split;
        cascade.split_far = far_split;
        cascade.radius = r;
        cascade.texel = texel;
        near_split = far_split;
    }
    return out;
}

bool caster_in_cascade(const ShadowCascade& cascade, glm::vec3 centre, float radius) {
    const glm::mat4& m = cascade.view_proj;  // orthographic: clip w = 1, each clip axis affine in the position
    const glm::vec4 c = m * glm::vec4(centre, 1.0f);
    auto extent = [&](int axis) { return radius * glm::length(glm::vec3(m[0][axis], m[1][axis], m[2][axis])); };
    if (std::abs(c.x) > 1.0f + extent(0) || std::abs(c.y) > 1.0f + extent(1)) return false;
    return c.z - extent(2) <= 1.0f;
}

}  // namespace lucerna
