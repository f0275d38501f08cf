#include "scene/animation.hpp"

#include <algorithm>
#include <cmath>

#include "scene/scene.hpp"

namespace lucerna {

namespace {

using Interpolation = GltfAnimationSampler::Interpolation;

void normalize4(float* q) {
    const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (len > 0.0f)
        for (int i = 0; i < 4; ++i) q[i] /= len;
    else
        q[0] = q[1] = q[2] = 0.0f, q[3] = 1.0f;
}

// Spherical interpolation the short way round (the glTF spec's reference: q1 negated when the dot is negative).
void slerp(const float* a, const float* b, float u, float* out) {
    float d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    float sign = 1.0f;
    if (d < 0.0f) d = -d, sign = -1.0f;
    float wa = 1.0f - u, wb = u;
    if (d < 0.9995f) {  // else nearly parallel: linear is exact enough, and sin(theta) would vanish
        const float theta = std::acos(d), s = std::sin(theta);
        wa = std::sin((1.0f - u) * theta) / s;
        wb = std::sin(u * theta) / s;
    }
    for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + sign * wb * b[i];
    normalize4(out);
}

// The quaternion a rig node has after the clip: glm's (w, x, y, z) from glTF's x, y, z, w.
glm::quat to_quat(const std::vector<float>& v) {
    return glm::normalize(glm::quat(v[3], v[0], v[1], v[2]));
}

}  // namespace

void sample_animation(const GltfAnimationSampler& s, float time, bool rotation, std::vector<float>& out) {
    const std::size_t keys = s.times.size();
    const bool cubic = s.interpolation == Interpolation::CubicSpline;
    const std::size_t per_key = cubic ? 3 : 1;
    const std::size_t n = keys ? s.values.size() / (keys * per_key) : 0;  // floats per element
    out.assign(n, 0.0f);
    if (n == 0) return;
    // Element e (0 in-tangent, 1 value, 2 out-tangent for cubic splines) of key k.
    auto at = [&](std::size_t k, std::size_t e) { return &s.values[(k * per_key + (cubic ? e : 0)) * n]; };
    auto copy = [&](const float* v) {
        std::copy(v, v + n, out.begin());
        if (rotation && n == 4) normalize4(out.data());
    };
    if (time <= s.times.front() || keys == 1) return copy(at(0, 1));
    if (time >= s.times.back()) return copy(at(keys - 1, 1));
    const std::size_t k1 = std::size_t(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin());
    const std::size_t k0 = k1 - 1;
    const float t0 = s.times[k0], dt = s.times[k1] - t0;
    const float u = dt > 0.0f ? (time - t0) / dt : 0.0f;
    switch (s.interpolation) {
        case Interpolation::Step:
            return copy(at(k0, 1));
        case Interpolation::Linear:
            if (rotation && n == 4) return slerp(at(k0, 1), at(k1, 1), u, out.data());
            for (std::size_t i = 0; i < n; ++i) out[i] = at(k0, 1)[i] + u * (at(k1, 1)[i] - at(k0, 1)[i]);
            return;
        case Interpolation::CubicSpline: {
            // Hermite: p(u) = (2u^3 - 3u^2 + 1) p0 + (u^3 - 2u^2 + u) dt m0 + (-2u^3 + 3u^2) p1 + (u^3 - u^2) dt m1,
            // m0 the out-tangent of key k0, m1 the in-tangent of key k1 (glTF 2.0 spec, appendix C).
            const float u2 = u * u, u3 = u2 * u;
            const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
            const float *p0 = at(k0, 1), *m0 = at(k0, 2), *p1 = at(k1, 1), *m1 = at(k1, 0);
            for (std::size_t i = 0; i < n; ++i)
                out[i] = h00 * p0[i] + h10 * dt * m0[i] + h01 * p1[i] + h11 * dt * m1[i];
            if (rotation && n == 4) normalize4(out.data());
            return;
        }
    }
}

std::vector<int> rig_parents(const GltfModel& model) {
    std::vector<int> parent(model.nodes.size(), -1);
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        for (int child : model.nodes[i].children)
            if (parent[std::size_t(child)] < 0) parent[std::size_t(child)] = int(i);
    return parent;
}

std::vector<AnimationClip> Scene::clips() const {
    std::vector<AnimationClip> out;
    for (const AnimationRig& rig : rigs)
        for (std::size_t i = out.size(); i < rig.model->animations.size(); ++i)
            out.push_back({rig.model->animations[i].name, rig.model->animations[i].duration});
    return out;
}

void Scene::animate(float seconds, int clip) {
    for (const AnimationRig& rig : rigs) pose_rig(rig, seconds, clip, objects);
}

void pose_rig(const AnimationRig& rig, float seconds, int clip, std::vector<SceneObject>& objects) {
    std::vector<float> value;
    {
        const GltfModel& model = *rig.model;
        const std::size_t count = model.nodes.size();
        // Every node's local TRS: its own, then what the clip's channels say at `seconds`.
        std::vector<glm::vec3> t(count), s(count);
        std::vector<glm::quat> r(count);
        std::vector<char> animated(count, 0);
        std::vector<std::vector<float>> weights(count);
        for (std::size_t i = 0; i < count; ++i) {
            t[i] = model.nodes[i].translation;
            r[i] = model.nodes[i].rotation;
            s[i] = model.nodes[i].scale;
        }
        if (clip >= 0 && std::size_t(clip) < model.animations.size()) {
            const GltfAnimation& animation = model.animations[std::size_t(clip)];
            for (const GltfAnimationChannel& channel : animation.channels) {
                const auto node = std::size_t(channel.node);
                using Path = GltfAnimationChannel::Path;
                sample_animation(animation.samplers[std::size_t(channel.sampler)], seconds,
                                 channel.path == Path::Rotation, value);
                switch (channel.path) {
                    case Path::Translation:
                        t[node] = {value[0], value[1], value[2]};
                        break;
                    case Path::Rotation:
                        r[node] = to_quat(value);
                        break;
                    case Path::Scale:
                        s[node] = {value[0], value[1], value[2]};
                        break;
                    case Path::Weights:
                        weights[node] = value;
                        break;
                }
                if (channel.path != Path::Weights) animated[node] = 1;
            }
        }
        // World matrices through each node's (first) parent; a cycle is cut where it closes.
        const std::vector<int>& parent = rig.parents;
        std::vector<glm::mat4> world(count);
        std::vector<char> state(count, 0);  // 0 to do, 1 on the chain being walked, 2 done
        std::vector<std::size_t> chain;
        auto local = [&](std::size_t i) {
            return model.nodes[i].has_matrix && !animated[i] ? model.nodes[i].local : trs_matrix(t[i], r[i], s[i]);
        };
        // Walks up to the first done node (or a root, or where a cycle closes) and composes back down: no recursion,
        // so a file's chain of a million nodes cannot exhaust the stack.
        auto world_of = [&](std::size_t node) -> const glm::mat4& {
            chain.clear();
            for (std::size_t i = node; state[i] == 0;) {
                state[i] = 1;
                chain.push_back(i);
                if (parent[i] < 0) break;
                i = std::size_t(parent[i]);
            }
            for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
                const int p = parent[*it];
                world[*it] = p >= 0 && state[std::size_t(p)] == 2 ? world[std::size_t(p)] * local(*it) : local(*it);
                state[*it] = 2;
            }
            return world[node];
        };
        for (const AnimationRig::Instance& instance : rig.instances) {
            if (instance.object >= objects.size()) continue;
            SceneObject& object = objects[instance.object];
            const GltfNode& node = model.nodes[std::size_t(instance.node)];
            const MeshDeformation* deformation = object.mesh.data ? &object.mesh.data->deformation : nullptr;
            const bool skinned = deformation && deformation->skinned() && node.skin >= 0;
            // A skinned mesh ignores its node's transform: the joints place it (glTF 2.0, "Skins").
            const glm::mat4 m = skinned ? rig.placement : rig.placement * world_of(std::size_t(instance.node));
            object.transform = Transform::from_matrix(m);
            object.pose.joint_matrices.clear();
            if (skinned) {
                const GltfSkin& skin = model.skins[std::size_t(node.skin)];
                for (std::size_t j = 0; j < skin.joints.size(); ++j)
                    object.pose.joint_matrices.push_back(skin.joints[j] >= 0 ? world_of(std::size_t(skin.joints[j])) *
                                                                                   skin.inverse_bind[j]
                                                                             : glm::mat4(1.0f));
            }
            if (deformation && deformation->morphed()) {
                const std::vector<float>& w = !weights[std::size_t(instance.node)].empty()
                                                  ? weights[std::size_t(instance.node)]
                                              : !node.weights.empty() ? node.weights
                                                                      : deformation->default_weights;
                object.pose.weights.assign(deformation->target_count, 0.0f);
                std::copy_n(w.begin(), std::min<std::size_t>(w.size(), deformation->target_count),
                            object.pose.weights.begin());
            }
        }
    }
}

Bounds SceneObject::local_bounds() const {
    if (!mesh.data) return Bounds{};
    if (!deformed()) return mesh.data->bounds;
    return deformed_bounds(mesh.data->bounds, mesh.data->deformation, pose);
}

}  // namespace lucerna
