#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "core/error.hpp"

namespace lucerna {

Bounds Scene::bounds() const {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (const auto& object : objects) {
        if (!object.mesh.data) continue;
        const Bounds b = object.local_bounds();
        const glm::mat4 m = object.transform.matrix();
        for (int i = 0; i < 8; ++i) {
            glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
            glm::vec3 p = glm::vec3(m * glm::vec4(corner, 1.0f));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            any = true;
        }
    }
    if (!any) return Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
    return Bounds{lo, hi};
}

MaterialHandle Scene::add_material(SceneMaterial material) {
    materials.push_back(std::move(material));
    return MaterialHandle(materials.size() - 1);
}

void Scene::append(Scene other) {
    const auto base = MaterialHandle(materials.size());
    for (SceneMaterial& m : other.materials) materials.push_back(std::move(m));
    for (AnimationRig& rig : other.rigs) {
        for (AnimationRig::Instance& instance : rig.instances) instance.object += objects.size();
        rigs.push_back(std::move(rig));
    }
    for (SceneObject& object : other.objects) {
        for (MaterialHandle& handle : object.mesh.materials) handle += base;
        objects.push_back(std::move(object));
    }
    lights.insert(lights.end(), other.lights.begin(), other.lights.end());
    diagnostics.append(other.diagnostics);
}

std::size_t Scene::point_light_count() const {
    return std::size_t(std::count_if(lights.begin(), lights.end(), [](const Light& l) { return l.local(); }));
}

Camera frame_bounds(const Bounds& bounds, float fov_y_degrees, float aspect) {
    Camera camera;
    camera.fov_y_degrees = fov_y_degrees;
    const float radius = std::max(bounds.radius(), 1e-3f);
    const float half_fov_y = glm::radians(fov_y_degrees) * 0.5f;
    // The bounding sphere inside the vertical field of view.
    float distance = radius / std::sin(half_fov_y);
    const glm::vec3 direction = glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f));
    camera.target = bounds.center();
    if (aspect > 0.0f) {
        // The horizontal field of view: every corner of the box inside 95% of it (a corner at `across` from the view
        // axis and `towards` the camera needs (distance - towards) * 0.95 tan(half_fov_x) >= |across|), or the
        // sphere inside all of it, whichever is nearer. At any aspect >= 1 the sphere already fits the (wider)
        // horizontal field at the vertical distance, so landscape framing is exactly what it was.
        const float half_fov_x = std::atan(std::tan(half_fov_y) * aspect);
        const float tan_half_x = std::tan(half_fov_x) * 0.95f;
        const glm::vec3 right = glm::normalize(glm::cross(-direction, glm::vec3(0.0f, 1.0f, 0.0f)));
        float box_distance = 0.0f;
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner((i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                                   (i & 4) ? bounds.max.z : bounds.min.z);
            const glm::vec3 offset = corner - camera.target;
            box_distance =
                std::max(box_distance, glm::dot(offset, direction) + std::abs(glm::dot(offset, right)) / tan_half_x);
        }
        distance = std::max(distance, std::min(box_distance, radius / std::sin(half_fov_x)));
    }
    camera.eye = camera.target + direction * distance;
    camera.near_plane = std::max(distance - radius * 1.5f, distance * 0.01f);
    camera.far_plane = distance + radius * 2.0f;
    return camera;
}

namespace {
glm::vec3 parse_vec3(const std::string& text, const std::string& whole) {
    std::stringstream ss(text);
    glm::vec3 v;
    char c1 = 0, c2 = 0;
    if (!(ss >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !(ss >> std::ws).eof())
        throw Error("--camera '" + whole + "': expected auto or EYE:TARGET as x,y,z:x,y,z");
    return v;
}
}  // namespace

Camera parse_camera(const std::string& text, const Bounds& bounds, float aspect) {
    if (text.empty() || text == "auto") return frame_bounds(bounds, 45.0f, aspect);
    auto colon = text.find(':');
    if (colon == std::string::npos) throw Error("--camera '" + text + "': expected auto or EYE:TARGET as x,y,z:x,y,z");
    Camera camera;
    camera.eye = parse_vec3(text.substr(0, colon), text);
    camera.target = parse_vec3(text.substr(colon + 1), text);
    if (glm::length(camera.eye - camera.target) < 1e-6f) throw Error("--camera '" + text + "': eye equals target");
    const float distance = glm::length(camera.eye - camera.target);
    const float reach = distance + bounds.radius() * 2.0f + glm::length(bounds.center() - camera.target);
    camera.near_plane = std::max(reach * 1e-3f, 1e-3f);
    camera.far_plane = reach * 1.5f;
    return camera;
}

void add_random_point_lights(Scene& scene, int count, unsigned seed) {
    if (count <= 0) return;
    const Bounds b = scene.bounds();
    const glm::vec3 margin = b.size() * 0.1f + glm::vec3(1e-3f);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    // A radius of a quarter of the bounds' diagonal: each light touches a part of the scene, not all of it.
    const float radius = std::max(b.radius() * 0.5f, 1e-3f);
    // Keep the sum of light roughly constant as the count grows so pictures stay readable.
    const float intensity = std::min(1.5f, 6.0f / std::sqrt(float(count)));
    for (int i = 0; i < count; ++i) {
        Light light;
        light.type = Light::Type::Point;
        glm::vec3 t(unit(rng), unit(rng), unit(rng));
        light.position = (b.min - margin) + t * (b.size() + 2.0f * margin);
        const float hue = unit(rng);
        glm::vec3 rgb = glm::clamp(
            glm::abs(glm::fract(glm::vec3(hue) + glm::vec3(1.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f - 3.0f) - 1.0f, 0.0f,
            1.0f);
        light.color = glm::mix(glm::vec3(1.0f), rgb, 0.7f);
        light.intensity = intensity;
        light.radius = radius;
        scene.lights.push_back(light);
    }
}

}  // namespace lucerna
