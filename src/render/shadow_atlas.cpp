#include "render/shadow_atlas.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numeric>

#include "common/bindings.h"
#include "render/light_shape.hpp"

namespace lucerna {

namespace {

int floor_pow2(int v) {
    int p = 1;
    while (p * 2 <= v) p *= 2;
    return p;
}

int ceil_pow2(int v) {
    int p = 1;
    while (p < v) p *= 2;
    return p;
}

// The x (even bits) and y (odd bits) of a Z-order index.
glm::ivec2 morton_decode(std::uint32_t k) {
    glm::ivec2 p(0);
    for (int bit = 0; bit < 16; ++bit) {
        p.x |= int((k >> (2 * bit)) & 1u) << bit;
        p.y |= int((k >> (2 * bit + 1)) & 1u) << bit;
    }
    return p;
}

struct FaceBasis {
    glm::vec3 dir, up;
};
// GL's cube-map face order; any up along an axis keeps the square frustum on the face's quadrant.
constexpr std::array<FaceBasis, 6> kCubeFaces{{{{1, 0, 0}, {0, -1, 0}},
                                               {{-1, 0, 0}, {0, -1, 0}},
                                               {{0, 1, 0}, {0, 0, 1}},
                                               {{0, -1, 0}, {0, 0, -1}},
                                               {{0, 0, 1}, {0, -1, 0}},
                                               {{0, 0, -1}, {0, -1, 0}}}};

constexpr float kSingleFaceCosOuter = 0.5f;  // a spot opening up to 60 degrees from its axis: one face

bool single_face(const LocalShadowLight& light) {
    return light_shape::ls_is_spot(light.spot) && light_shape::ls_cos_outer(light.spot) >= kSingleFaceCosOuter;
}

}  // namespace

float local_shadow_brightness(glm::vec3 color_intensity, bool inverse_square, float radius) {
    const float luminance = glm::dot(glm::max(color_intensity, glm::vec3(0.0f)), glm::vec3(0.2126f, 0.7152f, 0.0722f));
    if (!inverse_square) return luminance;
    const float quarter = std::max(radius * 0.25f, 1e-3f);
    return luminance / (quarter * quarter);
}

std::array<glm::vec4, 6> frustum_planes(const glm::mat4& m) {
    const glm::mat4 t = glm::transpose(m);  // rows of m
    std::array<glm::vec4, 6> planes{t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[3] + t[2], t[3] - t[2]};
    for (glm::vec4& p : planes) p /= std::max(glm::length(glm::vec3(p)), 1e-20f);
    return planes;
}

bool sphere_in_frustum(const std::array<glm::vec4, 6>& planes, glm::vec3 centre, float radius) {
    for (const glm::vec4& p : planes)
        if (glm::dot(glm::vec3(p), centre) + p.w < -radius) return false;
    return true;
}

bool face_visible(const ShadowFace& face, const std::array<glm::vec4, 6>& camera_planes, float margin) {
    const glm::mat4 inv = glm::inverse(face.view_proj);
    std::array<glm::vec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 c =
            inv * glm::vec4((i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f, 1.0f);
        corners[std::size_t(i)] = glm::vec3(c) / c.w;
    }
    for (const glm::vec4& p : camera_planes) {
        bool all_outside = true;
        for (const glm::vec3& c : corners) all_outside &= glm::dot(glm::vec3(p), c) + p.w < -margin;
        if (all_outside) return false;
    }
    return true;
}

namespace {
// light_screen_share with the view's planes given (plan_local_shadows makes them once for every light).
float screen_share(const LocalShadowLight& light, const Camera& camera, float aspect,
                   const std::array<glm::vec4, 6>& view) {
    const glm::vec4 sphere = light_shape::ls_bounding_sphere(glm::vec4(light.position, light.radius), light.spot);
    const glm::vec3 centre(sphere);
    const float r = sphere.w;
    if (!sphere_in_frustum(view, centre, r)) return 0.0f;
    constexpr float kPi = 3.14159265f;
    float share = 1.0f;
    if (camera.orthographic) {
        const float h = std::max(camera.ortho_half_height, 1e-6f);
        share = kPi * r * r / (4.0f * h * h * aspect);
    } else {
        const float d = glm::length(centre - camera.eye);
        if (d > r) {
            // The sphere's angular radius as a tangent against the half field of view's: its disc on the screen.
            const float t = r / std::sqrt(d * d - r * r);
            const float th = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
            share = kPi * (t / th) * (t / th) / (4.0f * aspect);
        }
    }
    return std::min(share, 1.0f);
}

float clamp_aspect(float aspect) {
    return std::max(aspect, 1e-3f);
}
}  // namespace

float light_screen_share(const LocalShadowLight& light, const Camera& camera, float aspect) {
    aspect = clamp_aspect(aspect);
    return screen_share(light, camera, aspect, frustum_planes(camera.projection(aspect) * camera.view()));
}

float light_importance(const LocalShadowLight& light, const Camera& camera, float aspect) {
    return std::max(light.brightness, 0.0f) * light_screen_share(light, camera, aspect);
}

LocalShadowPlan plan_local_shadows(std::span<const LocalShadowLight> lights, const Camera& camera, float aspect,
                                   const LocalShadowSetup& setup) {
    LocalShadowPlan plan;
    const int wanted = std::clamp(setup.lights, 0, MAX_SHADOW_LIGHTS);
    if (wanted == 0 || lights.empty() || setup.max_layers <= 0) return plan;
    aspect = clamp_aspect(aspect);
    const std::array<glm::vec4, 6> view = frustum_planes(camera.projection(aspect) * camera.view());
    std::vector<float> importance(lights.size()), share(lights.size());
    for (std::size_t i = 0; i < lights.size(); ++i) {
        share[i] = screen_share(lights[i], camera, aspect, view);
        importance[i] = std::max(lights[i].brightness, 0.0f) * share[i];
    }
    std::vector<int> order(lights.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return importance[std::size_t(a)] > importance[std::size_t(b)]; });

    const int page = floor_pow2(std::max(setup.layer_size, kMinShadowTile));  // the packed square of each layer
    const int top = std::clamp(floor_pow2(std::max(setup.resolution, kMinShadowTile)), kMinShadowTile, page);
    for (int index : order) {
        const float imp = importance[std::size_t(index)];
        if (int(plan.lights.size()) >= wanted || !(imp > 0.0f)) break;
        const float ratio = plan.lights.empty() ? 1.0f : imp / plan.lights.front().importance;
        ShadowedLight s;
        s.light = index;
        s.importance = imp;
        s.faces = single_face(lights[std::size_t(index)]) ? 1 : 6;
        s.share = share[std::size_t(index)];
        int size = floor_pow2(std::max(int(float(top) * std::sqrt(ratio)), 1));
        if (setup.screen_pixels > 0) {  // the disc's diameter in pixels, up to the next power of two
            const float diameter = 2.0f * std::sqrt(s.share * float(setup.screen_pixels) / 3.14159265f);
            size = std::min(size, ceil_pow2(int(std::ceil(diameter))));
        }
        s.size = std::clamp(size, kMinShadowTile, top);
        plan.lights.push_back(s);
    }
    // Fit the layers: halve every face until they do; drop the least important lights if even the smallest do not.
    const long long capacity = (long long)setup.max_layers * page * page;
    auto area = [&] {
        long long a = 0;
        for (const ShadowedLight& s : plan.lights) a += (long long)s.faces * s.size * s.size;
        return a;
    };
    while (area() > capacity) {
        bool halved = false;
        for (ShadowedLight& s : plan.lights)
            if (s.size > kMinShadowTile) s.size /= 2, halved = true;
        if (!halved) plan.lights.pop_back();
    }

    // Each face's projection, then its place in the atlas.
    for (int li = 0; li < int(plan.lights.size()); ++li) {
        ShadowedLight& s = plan.lights[std::size_t(li)];
        const LocalShadowLight& light = lights[std::size_t(s.light)];
        const float widen = float(s.size) / float(std::max(s.size - 2 * kShadowFaceBorder, 1));
        float tan_half = widen;  // a cube face covers 45 degrees either side of its axis
        std::span<const FaceBasis> bases = kCubeFaces;
        FaceBasis spot_basis{};
        if (s.faces == 1) {
            const glm::vec3 axis = glm::normalize(glm::vec3(light.spot));
            const glm::vec3 up = std::abs(axis.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            spot_basis = {axis, up};
            bases = std::span<const FaceBasis>(&spot_basis, 1);
            const float c = std::clamp(light_shape::ls_cos_outer(light.spot), kSingleFaceCosOuter, 1.0f);
            tan_half = std::max(std::sqrt(1.0f - c * c) / c, 1e-3f) * widen;
        }
        s.near_plane = std::clamp(light.radius * 1e-3f, 1e-4f, light.radius * 0.5f);
        s.texel_scale = 2.0f * tan_half / float(s.size);
        s.first_face = int(plan.faces.size());
        const glm::mat4 proj = glm::perspective(2.0f * std::atan(tan_half), 1.0f, s.near_plane, light.radius);
        for (const FaceBasis& b : bases) {
            ShadowFace f;
            f.view_proj = proj * glm::lookAt(light.position, light.position + b.dir, b.up);
            f.size = s.size;
            f.light = li;
            plan.faces.push_back(f);
        }
    }
    std::vector<int> by_size(plan.faces.size());
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](int a, int b) { return plan.faces[std::size_t(a)].size > plan.faces[std::size_t(b)].size; });
    long long offset = 0;  // texels along the Z-order curve through all layers
    const long long per_layer = (long long)page * page;
    for (int i : by_size) {
        ShadowFace& f = plan.faces[std::size_t(i)];
        const long long cell = (long long)f.size * f.size;
        f.layer = int(offset / per_layer);
        f.origin = morton_decode(std::uint32_t((offset % per_layer) / cell)) * f.size;
        offset += cell;
    }
    plan.layers = int((offset + per_layer - 1) / per_layer);
    return plan;
}

}  // namespace lucerna
