// glTF nodes (TRS or matrix), scenes' roots, cameras and KHR_lights_punctual lights; flattening to world space.
#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_internal.hpp"
#include "assets/tinygltf_config.hpp"

namespace lucerna::gltf {

namespace {

bool all_finite(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

// Fills out.local (and its TRS parts).
void local_matrix(const Context& c, const tinygltf::Node& n, const std::string& where, GltfNode& out) {
    if (!n.matrix.empty()) {
        out.has_matrix = true;
        if (n.matrix.size() == 16 && all_finite(n.matrix)) {
            glm::mat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(n.matrix[std::size_t(i)]);  // column-major
            out.local = m;
            return;
        }
        c.warn(where + "/matrix", "needs 16 finite numbers; identity used");
        out.local = glm::mat4(1.0f);
        return;
    }
    glm::vec3 t(0.0f), s(1.0f);
    glm::quat r(1.0f, 0.0f, 0.0f, 0.0f);  // glm::quat(w, x, y, z)
    if (!n.translation.empty()) {
        if (n.translation.size() == 3 && all_finite(n.translation))
            t = {float(n.translation[0]), float(n.translation[1]), float(n.translation[2])};
        else
            c.warn(where + "/translation", "needs 3 finite numbers; ignored");
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() == 4 && all_finite(n.rotation)) {  // glTF order: x, y, z, w
            r = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]));
            const float len = glm::length(r);
            if (len > 0.0f)
                r /= len;
            else
                r = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
        } else {
            c.warn(where + "/rotation", "needs 4 finite numbers; ignored");
        }
    }
    if (!n.scale.empty()) {
        if (n.scale.size() == 3 && all_finite(n.scale))
            s = {float(n.scale[0]), float(n.scale[1]), float(n.scale[2])};
        else
            c.warn(where + "/scale", "needs 3 finite numbers; ignored");
    }
    out.translation = t;
    out.rotation = r;
    out.scale = s;
    out.local = trs_matrix(t, r, s);
}

int checked(const Context& c, int index, std::size_t size, const std::string& where, const char* what) {
    if (index < 0) return -1;
    if (std::size_t(index) < size) return index;
    c.warn(where, std::string(what) + " " + std::to_string(index) + " does not exist; ignored");
    return -1;
}

void read_nodes(const Context& c) {
    const std::size_t count = c.model.nodes.size();
    for (std::size_t i = 0; i < count; ++i) {
        const tinygltf::Node& src = c.model.nodes[i];
        const std::string where = "/nodes/" + std::to_string(i);
        GltfNode n;
        n.name = src.name.empty() ? "node " + std::to_string(i) : src.name;
        local_matrix(c, src, where, n);
        n.mesh = checked(c, src.mesh, c.model.meshes.size(), where + "/mesh", "mesh");
        n.camera = checked(c, src.camera, c.model.cameras.size(), where + "/camera", "camera");
        auto light = src.extensions.find("KHR_lights_punctual");
        if (light != src.extensions.end() && light->second.Has("light") && light->second.Get("light").IsNumber())
            n.light = checked(c, light->second.Get("light").GetNumberAsInt(), c.model.lights.size(),
                              where + "/extensions/KHR_lights_punctual/light", "light");
        n.skin = checked(c, src.skin, c.model.skins.size(), where + "/skin", "skin");
        if (n.skin >= 0 && n.mesh < 0) c.warn(where + "/skin", "a skin on a node without a mesh; ignored");
        for (double w : src.weights) n.weights.push_back(std::isfinite(w) ? float(w) : 0.0f);
        for (std::size_t k = 0; k < src.children.size(); ++k) {
            const int child = checked(c, src.children[k], count, where + "/children/" + std::to_string(k), "node");
            if (child == int(i))
                c.warn(where + "/children/" + std::to_string(k), "a node cannot be its own child; ignored");
            else if (child >= 0)
                n.children.push_back(child);
        }
        c.out.nodes.push_back(std::move(n));
    }
    // Roots: the default scene, else the first, else every node nobody names as a child.
    const int scene = c.model.defaultScene >= 0 && std::size_t(c.model.defaultScene) < c.model.scenes.size()
                          ? c.model.defaultScene
                          : (c.model.scenes.empty() ? -1 : 0);
    if (c.model.defaultScene >= 0 && scene != c.model.defaultScene)
        c.warn("/scene", "scene " + std::to_string(c.model.defaultScene) + " does not exist; " +
                             (scene >= 0 ? "using scene 0" : "the file has no scenes: drawing every root node"));
    if (scene >= 0) {
        const auto& roots = c.model.scenes[std::size_t(scene)].nodes;
        for (std::size_t k = 0; k < roots.size(); ++k) {
            const int r =
                checked(c, roots[k], count, "/scenes/" + std::to_string(scene) + "/nodes/" + std::to_string(k), "node");
            if (r >= 0) c.out.roots.push_back(r);
        }
    } else {
        std::vector<bool> child(count, false);
        for (const GltfNode& n : c.out.nodes)
            for (int k : n.children) child[std::size_t(k)] = true;
        for (std::size_t i = 0; i < count; ++i)
            if (!child[i]) c.out.roots.push_back(int(i));
    }
}

void read_cameras(const Context& c) {
    for (std::size_t i = 0; i < c.model.cameras.size(); ++i) {
        const tinygltf::Camera& src = c.model.cameras[i];
        const std::string where = "/cameras/" + std::to_string(i);
        GltfCamera cam;
        cam.name = src.name.empty() ? "camera " + std::to_string(i) : src.name;
        auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
        if (src.type == "orthographic") {
            cam.type = GltfCamera::Type::Orthographic;
            const auto& o = src.orthographic;
            if (std::isfinite(o.xmag) && o.xmag != 0.0) cam.xmag = float(std::fabs(o.xmag));
            if (std::isfinite(o.ymag) && o.ymag != 0.0) cam.ymag = float(std::fabs(o.ymag));
            if (std::isfinite(o.znear) && o.znear >= 0.0) cam.znear = float(o.znear);
            cam.zfar = positive(o.zfar) && o.zfar > o.znear ? float(o.zfar) : cam.znear + 100.0f;
        } else {
            if (src.type != "perspective")
                c.warn(where + "/type", "unknown camera type \"" + src.type + "\"; perspective");
            const auto& p = src.perspective;
            if (positive(p.yfov) && p.yfov < 3.14159)
                cam.yfov = float(p.yfov);
            else
                c.warn(where + "/perspective/yfov", "not in (0, pi); using 0.8");
            if (positive(p.aspectRatio)) cam.aspect_ratio = float(p.aspectRatio);
            if (positive(p.znear)) cam.znear = float(p.znear);
            cam.zfar = positive(p.zfar) && p.zfar > p.znear ? float(p.zfar) : 0.0f;
        }
        c.out.cameras.push_back(cam);
    }
}

void read_lights(const Context& c) {
    for (std::size_t i = 0; i < c.model.lights.size(); ++i) {
        const tinygltf::Light& src = c.model.lights[i];
        const std::string where = "/extensions/KHR_lights_punctual/lights/" + std::to_string(i);
        GltfLight l;
        l.name = src.name.empty() ? "light " + std::to_string(i) : src.name;
        if (src.type == "directional") {
            l.type = GltfLight::Type::Directional;
        } else if (src.type == "spot") {
            l.type = GltfLight::Type::Spot;
            // The spec's 0 <= inner < outer <= pi/2; out of range: its defaults (0, pi/4), said.
            const double inner = src.spot.innerConeAngle, outer = src.spot.outerConeAngle;
            if (std::isfinite(outer) && outer > 0.0 && outer <= 1.5707963268)
                l.outer_cone = float(outer);
            else
                c.warn(where + "/spot/outerConeAngle", "needs a number in (0, pi/2]; pi/4 used");
            if (std::isfinite(inner) && inner >= 0.0 && inner < l.outer_cone)
                l.inner_cone = float(inner);
            else
                c.warn(where + "/spot/innerConeAngle", "needs a number in [0, outerConeAngle); 0 used");
        } else if (src.type != "point") {
            c.warn(where + "/type", "unknown light type \"" + src.type + "\"; treated as a point light");
        }
        if (src.color.size() == 3 && all_finite(src.color))
            l.color = glm::max(glm::vec3(float(src.color[0]), float(src.color[1]), float(src.color[2])), 0.0f);
        else if (!src.color.empty())
            c.warn(where + "/color", "needs 3 finite numbers; white used");
        if (std::isfinite(src.intensity) && src.intensity >= 0.0)
            l.intensity = float(src.intensity);
        else
            c.warn(where + "/intensity", "needs a finite number >= 0; 1 used");
        if (std::isfinite(src.range) && src.range > 0.0) l.range = float(src.range);
        const float peak = l.intensity * std::max({l.color.r, l.color.g, l.color.b});
        l.radius = l.range > 0.0f ? l.range : std::sqrt(256.0f * peak);
        c.out.lights.push_back(l);
    }
}

}  // namespace

void read_nodes_cameras_lights(const Context& c) {
    read_cameras(c);
    read_lights(c);
    read_nodes(c);
}

}  // namespace lucerna::gltf

namespace lucerna {

glm::mat4 trs_matrix(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
    glm::mat4 m = glm::mat4_cast(r);
    m[0] *= s.x;
    m[1] *= s.y;
    m[2] *= s.z;
    m[3] = glm::vec4(t, 1.0f);
    return m;
}

GltfFlattened flatten_nodes(const GltfModel& model, Diagnostics& diagnostics) {
    GltfFlattened out;
    std::vector<bool> seen(model.nodes.size(), false);
    struct Item {
        int node;
        glm::mat4 parent;
    };
    std::vector<Item> stack;
    for (auto it = model.roots.rbegin(); it != model.roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f)});
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (item.node < 0 || std::size_t(item.node) >= model.nodes.size()) continue;
        if (seen[std::size_t(item.node)]) {
            diagnostics.warn(model.source, 0,
                             "/nodes/" + std::to_string(item.node) +
                                 ": reached twice (a cycle or a second parent); not entered again");
            continue;
        }
        seen[std::size_t(item.node)] = true;
        const GltfNode& n = model.nodes[std::size_t(item.node)];
        const glm::mat4 world = item.parent * n.local;
        if (n.mesh >= 0) out.meshes.push_back({item.node, n.mesh, world});
        if (n.camera >= 0) out.cameras.push_back({item.node, n.camera, world});
        if (n.light >= 0) out.lights.push_back({item.node, n.light, world});
        for (auto it = n.children.rbegin(); it != n.children.rend(); ++it) stack.push_back({*it, world});
    }
    return out;
}

}  // namespace lucerna
