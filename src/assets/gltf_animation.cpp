// glTF skins (joints, inverse bind matrices) and animations (samplers: key times and values; channels: which node's
// translation, rotation, scale or morph weights a sampler drives). Bad references are warned and dropped, so a
// file with one broken channel still plays the others.
#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_accessor.hpp"
#include "assets/gltf_internal.hpp"
#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE, kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT, kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

void read_skins(const Context& c) {
    const AccessorRequest matrices{"inverseBindMatrices", {TINYGLTF_TYPE_MAT4}, {kFloat}, false};
    for (std::size_t i = 0; i < c.model.skins.size(); ++i) {
        const tinygltf::Skin& src = c.model.skins[i];
        const std::string where = "/skins/" + std::to_string(i);
        GltfSkin skin;
        skin.name = src.name.empty() ? "skin " + std::to_string(i) : src.name;
        for (std::size_t k = 0; k < src.joints.size(); ++k) {
            int joint = src.joints[k];
            if (joint < 0 || std::size_t(joint) >= c.model.nodes.size()) {
                c.warn(where + "/joints/" + std::to_string(k),
                       "node " + std::to_string(joint) + " does not exist; the joint stays at its bind pose");
                joint = -1;
            }
            skin.joints.push_back(joint);
        }
        skin.inverse_bind.assign(skin.joints.size(), glm::mat4(1.0f));
        if (src.inverseBindMatrices >= 0) {
            int components = 0;
            const std::vector<float> m = read_floats(c.model, src.inverseBindMatrices, matrices, c.file,
                                                     where + "/inverseBindMatrices", components);
            if (m.size() / 16 < skin.joints.size())
                c.warn(where + "/inverseBindMatrices", std::to_string(m.size() / 16) + " matrices for " +
                                                           std::to_string(skin.joints.size()) +
                                                           " joints; identity for the rest");
            for (std::size_t k = 0; k < skin.joints.size() && (k + 1) * 16 <= m.size(); ++k) {
                bool finite = true;
                for (int e = 0; e < 16; ++e) finite &= std::isfinite(m[k * 16 + std::size_t(e)]);
                if (finite) skin.inverse_bind[k] = glm::make_mat4(&m[k * 16]);
            }
        }
        c.out.skins.push_back(std::move(skin));
    }
}

bool parse_path(const std::string& text, GltfAnimationChannel::Path& path) {
    using P = GltfAnimationChannel::Path;
    if (text == "translation")
        path = P::Translation;
    else if (text == "rotation")
        path = P::Rotation;
    else if (text == "scale")
        path = P::Scale;
    else if (text == "weights")
        path = P::Weights;
    else
        return false;
    return true;
}

// Reads sampler `s` of animation `a`; false (warned) when it cannot be used.
bool read_sampler(const Context& c, const tinygltf::AnimationSampler& src, const std::string& where,
                  GltfAnimationSampler& out) {
    using I = GltfAnimationSampler::Interpolation;
    if (src.interpolation == "STEP")
        out.interpolation = I::Step;
    else if (src.interpolation == "CUBICSPLINE")
        out.interpolation = I::CubicSpline;
    else if (src.interpolation != "LINEAR")
        c.warn(where + "/interpolation", "unknown interpolation \"" + src.interpolation + "\"; LINEAR used");
    int components = 0;
    const AccessorRequest input{"input", {TINYGLTF_TYPE_SCALAR}, {kFloat}, false};
    out.times = read_floats(c.model, src.input, input, c.file, where + "/input", components);
    // Outputs: floats, or (KHR_mesh_quantization) normalised integers for rotations and weights.
    const AccessorRequest output{"output",
                                 {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                 {kFloat, kByte, kUByte, kShort, kUShort},
                                 true};
    out.values = read_floats(c.model, src.output, output, c.file, where + "/output", out.components);
    if (out.times.empty()) {
        c.warn(where + "/input", "no keys; the sampler is ignored");
        return false;
    }
    for (std::size_t k = 0; k < out.times.size(); ++k)
        if (!std::isfinite(out.times[k]) || (k > 0 && out.times[k] < out.times[k - 1])) {
            c.warn(where + "/input",
                   "key times must be finite and increasing (key " + std::to_string(k) + "); the sampler is ignored");
            return false;
        }
    for (float& v : out.values)
        if (!std::isfinite(v)) v = 0.0f;
    return true;
}

void read_animations(const Context& c) {
    for (std::size_t a = 0; a < c.model.animations.size(); ++a) {
        const tinygltf::Animation& src = c.model.animations[a];
        const std::string where = "/animations/" + std::to_string(a);
        GltfAnimation anim;
        anim.name = src.name.empty() ? "animation " + std::to_string(a) : src.name;
        std::vector<int> usable(src.samplers.size(), -1);  // file sampler -> ours
        for (std::size_t s = 0; s < src.samplers.size(); ++s) {
            GltfAnimationSampler sampler;
            try {
                if (!read_sampler(c, src.samplers[s], where + "/samplers/" + std::to_string(s), sampler)) continue;
            } catch (const Error& e) {  // a bad accessor drops this sampler, not the file
                c.warn("", e.what());
                continue;
            }
            usable[s] = int(anim.samplers.size());
            anim.duration = std::max(anim.duration, sampler.times.back());
            anim.samplers.push_back(std::move(sampler));
        }
        for (std::size_t k = 0; k < src.channels.size(); ++k) {
            const tinygltf::AnimationChannel& ch = src.channels[k];
            const std::string at = where + "/channels/" + std::to_string(k);
            GltfAnimationChannel channel;
            if (!parse_path(ch.target_path, channel.path)) {
                c.warn(at + "/target/path", "\"" + ch.target_path + "\" is not animated here; channel ignored");
                continue;
            }
            if (ch.target_node < 0 || std::size_t(ch.target_node) >= c.out.nodes.size()) {
                if (ch.target_node >= 0 || ch.target_extensions.empty())  // KHR_animation_pointer has no node
                    c.warn(at + "/target/node",
                           "node " + std::to_string(ch.target_node) + " does not exist; channel ignored");
                continue;
            }
            if (ch.sampler < 0 || std::size_t(ch.sampler) >= usable.size() || usable[std::size_t(ch.sampler)] < 0) {
                c.warn(at + "/sampler", "sampler " + std::to_string(ch.sampler) + " is missing or unusable; ignored");
                continue;
            }
            channel.node = ch.target_node;
            channel.sampler = usable[std::size_t(ch.sampler)];
            const GltfAnimationSampler& s = anim.samplers[std::size_t(channel.sampler)];
            const int want = channel.path == GltfAnimationChannel::Path::Rotation  ? 4
                             : channel.path == GltfAnimationChannel::Path::Weights ? 1
                                                                                   : 3;
            const std::size_t per_key = s.interpolation == GltfAnimationSampler::Interpolation::CubicSpline ? 3 : 1;
            const std::size_t keys = s.times.size();
            const bool shape = s.components == want && s.values.size() % (keys * per_key) == 0 && !s.values.empty();
            if (!shape || (want != 1 && s.values.size() != keys * per_key * std::size_t(want))) {
                c.warn(at, "output has " + std::to_string(s.values.size()) + " values of " +
                               std::to_string(s.components) + " components for " + std::to_string(keys) +
                               " keys; channel ignored");
                continue;
            }
            if (c.out.nodes[std::size_t(channel.node)].has_matrix &&
                channel.path != GltfAnimationChannel::Path::Weights)
                c.warn(at, "animates a node given by `matrix` (the spec forbids it); its TRS replaces the matrix");
            anim.channels.push_back(channel);
        }
        c.out.animations.push_back(std::move(anim));
    }
}

}  // namespace

void read_skins_animations(const Context& c) {
    read_skins(c);
    read_animations(c);
}

}  // namespace lucerna::gltf
