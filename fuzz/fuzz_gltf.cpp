// libFuzzer target: any bytes as a .gltf (JSON) or .glb (binary, by its magic). lucerna::Error is the expected way
// to reject input; a crash, a sanitizer report or another exception escaping is a bug. Seeds: fuzz/corpus/gltf/,
// written by our test glTF writer (see scripts/fuzz.sh).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "assets/gltf_loader.hpp"
#include "core/error.hpp"
#include "scene/animation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        // No base folder: external URIs resolve to nothing and must fail cleanly.
        const lucerna::GltfModel model = lucerna::load_gltf_from_memory(bytes, "fuzz.gltf", "/nonexistent-fuzz-dir");
        for (const lucerna::GltfMesh& mesh : model.meshes) {
            const lucerna::MeshData& d = mesh.data;
            for (std::uint32_t i : d.indices)
                if (i >= d.vertices.size()) __builtin_trap();
            std::uint32_t next = 0;
            for (const lucerna::MaterialSet& set : d.sets) {
                const std::uint32_t per = set.primitive == lucerna::Primitive::Triangles ? 3u
                                          : set.primitive == lucerna::Primitive::Lines   ? 2u
                                                                                         : 1u;
                if (set.material >= d.materials.size() || set.first_index != next || set.index_count % per)
                    __builtin_trap();
                next += set.index_count;
            }
            if (next != d.indices.size()) __builtin_trap();
            for (const lucerna::Vertex& v : d.vertices)
                if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) || !std::isfinite(v.position.z) ||
                    !std::isfinite(v.tangent.x) || (v.tangent.w != 1.0f && v.tangent.w != -1.0f))
                    __builtin_trap();
            if (!d.extras.empty() && d.extras.size() != d.vertices.size()) __builtin_trap();  // COLOR_0, TEXCOORD_1
            // Skin and morph data: one block per vertex, and the CPU deformation runs over it with any pose.
            const lucerna::MeshDeformation& def = d.deformation;
            const std::size_t n = d.vertices.size();
            if (def.joints.size() != n * def.influences || def.weights.size() != n * def.influences ||
                def.position_deltas.size() != n * def.target_count ||
                (!def.normal_deltas.empty() && def.normal_deltas.size() != n * def.target_count) ||
                def.default_weights.size() != def.target_count)
                __builtin_trap();
            if (def.any()) {
                lucerna::DeformationPose pose;
                pose.joint_matrices.assign(def.joint_count / 2, glm::mat4(2.0f));  // some joints missing: identity
                pose.weights = def.default_weights;
                (void)lucerna::deform_vertices(d.vertices, def, pose);
                (void)lucerna::deformed_bounds(d.bounds, def, pose);
            }
        }
        // Every usable channel samples to the element size its path needs.
        std::vector<float> value;
        for (const lucerna::GltfAnimation& a : model.animations)
            for (const lucerna::GltfAnimationChannel& c : a.channels) {
                const auto& s = a.samplers.at(std::size_t(c.sampler));
                for (float t : {-1.0f, 0.0f, 0.5f * a.duration, a.duration, a.duration + 1.0f}) {
                    lucerna::sample_animation(s, t, c.path == lucerna::GltfAnimationChannel::Path::Rotation, value);
                    const std::size_t want = c.path == lucerna::GltfAnimationChannel::Path::Rotation  ? 4
                                             : c.path == lucerna::GltfAnimationChannel::Path::Weights ? value.size()
                                                                                                      : 3;
                    if (value.size() != want || c.node < 0 || std::size_t(c.node) >= model.nodes.size())
                        __builtin_trap();
                }
            }
        for (const lucerna::Material& m : model.materials)
            for (const auto* map :
                 {&m.diffuse_map, &m.normal_map, &m.metallic_roughness_map, &m.occlusion_map, &m.emissive_map})
                if (*map && ((*map)->image < 0 || std::size_t((*map)->image) >= model.images.size())) __builtin_trap();
        lucerna::Diagnostics d;
        const lucerna::GltfFlattened flat = lucerna::flatten_nodes(model, d);
        if (flat.meshes.size() > model.nodes.size()) __builtin_trap();
    } catch (const lucerna::Error&) {
    }
    return 0;
}
