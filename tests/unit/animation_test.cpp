// Skins, morph targets and animation on the CPU (docs/animation.md): keyframe sampling against closed forms, the
// loader's per-vertex skin and morph data, Scene::animate against hand-computed poses, the posed bounds, and bad
// input reported with its JSON path. The GPU's deform step is compared with the CPU's in tests/gl/deform_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "app/scene_setup.hpp"
#include "assets/gltf_loader.hpp"
#include "core/error.hpp"
#include "scene/scene_loader.hpp"
#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

using Interp = GltfAnimationSampler::Interpolation;

std::string all(const Diagnostics& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics.items()) text += d.text() + "\n";
    return text;
}

GltfAnimationSampler sampler(Interp interpolation, std::vector<float> times, std::vector<float> values) {
    GltfAnimationSampler s;
    s.interpolation = interpolation;
    s.times = std::move(times);
    s.values = std::move(values);
    return s;
}

float at(const GltfAnimationSampler& s, float t, std::size_t i = 0, bool rotation = false) {
    std::vector<float> out;
    sample_animation(s, t, rotation, out);
    return out.at(i);
}

TEST(AnimationSampler, LinearStepAndClampedEnds) {
    const auto linear = sampler(Interp::Linear, {1.0f, 3.0f}, {10.0f, 20.0f});
    EXPECT_FLOAT_EQ(at(linear, 2.0f), 15.0f);
    EXPECT_FLOAT_EQ(at(linear, 2.5f), 17.5f);
    EXPECT_FLOAT_EQ(at(linear, 0.0f), 10.0f);  // before the first key: the first value
    EXPECT_FLOAT_EQ(at(linear, 9.0f), 20.0f);  // after the last: the last
    const auto step = sampler(Interp::Step, {0.0f, 1.0f, 2.0f}, {1.0f, 2.0f, 3.0f});
    EXPECT_FLOAT_EQ(at(step, 0.99f), 1.0f);
    EXPECT_FLOAT_EQ(at(step, 1.0f), 2.0f);
    EXPECT_FLOAT_EQ(at(step, 1.5f), 2.0f);
}

TEST(AnimationSampler, CubicSplineIsTheSpecsHermite) {
    // Zero tangents: p(u) = p0 + (p1 - p0)(3u^2 - 2u^3), a smoothstep. Keys are (in, value, out).
    const auto flat = sampler(Interp::CubicSpline, {0.0f, 2.0f}, {0, 0, 0, 0, 4, 0});
    for (float u : {0.25f, 0.5f, 0.75f}) EXPECT_NEAR(at(flat, 2.0f * u), 4.0f * (3 * u * u - 2 * u * u * u), 1e-5f);
    // Tangents are per second, scaled by the key interval: out-tangent 1 of key 0 with dt = 2 gives slope 1 at t = 0
    // for a curve that otherwise stays at 0, i.e. p(u) = dt * (u^3 - 2u^2 + u).
    const auto sloped = sampler(Interp::CubicSpline, {0.0f, 2.0f}, {0, 0, 1, 0, 0, 0});
    const float u = 0.3f;
    EXPECT_NEAR(at(sloped, 2.0f * u), 2.0f * (u * u * u - 2 * u * u + u), 1e-5f);
}

TEST(AnimationSampler, RotationsSlerpTheShortWayAndStayUnit) {
    const float s = std::sqrt(0.5f);
    // 0 and 90 degrees about Z, the second written as its negation (the same rotation): halfway must be 45 degrees,
    // not the long way round through 225.
    const auto r = sampler(Interp::Linear, {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, -s, -s});
    std::vector<float> q;
    sample_animation(r, 0.5f, true, q);
    const float angle = 2.0f * std::atan2(std::abs(q[2]), std::abs(q[3]));
    EXPECT_NEAR(glm::degrees(angle), 45.0f, 1e-3f);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-5f);
}

TEST(AnimationLoad, SkinnedCylinderHasNormalisedInfluencesSkinAndClips) {
    const GltfModel m = load_gltf_from_memory(skinned_cylinder().gltf_embedded(), "cylinder.gltf", ".");
    ASSERT_EQ(m.meshes.size(), 1u);
    const MeshDeformation& d = m.meshes[0].data.deformation;
    EXPECT_EQ(d.influences, 4u);
    EXPECT_EQ(d.joint_count, 2u);
    EXPECT_FALSE(d.morphed());
    const std::size_t n = m.meshes[0].data.vertices.size();
    ASSERT_EQ(n, std::size_t(kCylinderRings * kCylinderSegments));
    for (std::size_t v = 0; v < n; ++v) {
        float total = 0.0f;
        for (int k = 0; k < 4; ++k) total += d.weights[v * 4 + std::size_t(k)];
        EXPECT_NEAR(total, 1.0f, 1e-6f);
    }
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints, (std::vector<int>{1, 2}));
    EXPECT_FLOAT_EQ(m.skins[0].inverse_bind[1][3][1], -1.0f);
    ASSERT_EQ(m.animations.size(), 2u);
    EXPECT_EQ(m.animations[0].name, "bend");
    EXPECT_FLOAT_EQ(m.animations[0].duration, 1.0f);
    EXPECT_EQ(m.animations[1].samplers[0].interpolation, Interp::CubicSpline);
    EXPECT_EQ(m.nodes[0].skin, 0);
    for (const Diagnostic& w : m.diagnostics.items()) ADD_FAILURE() << w.text();
}

Scene load(const std::string& name, const GltfWriter& w) {
    AssetCache assets;
    return load_written_gltf("animation_" + name, w, assets);
}

// Where a vertex of the cylinder's top ring (weight 1 on tip) lands with tip turned `degrees` about Z at (0, 1, 0).
glm::vec3 bent_top(const glm::vec3& rest, float degrees) {
    const float a = glm::radians(degrees);
    const glm::vec3 p = rest - glm::vec3(0, 1, 0);
    return glm::vec3(p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a), p.z) +
           glm::vec3(0, 1, 0);
}

TEST(AnimationPose, BendTurnsTheTipAndIgnoresTheMeshNodesTransform) {
    Scene scene = load("bend", skinned_cylinder());
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_EQ(scene.rigs.size(), 1u);
    ASSERT_EQ(scene.clips().size(), 2u);
    const SceneObject& object = scene.objects[0];
    const std::vector<Vertex>& rest = object.mesh.data->vertices;
    for (float t : {0.0f, 0.5f, 1.0f}) {
        scene.animate(t, 0);
        // The node's (5, 0, 0) does not move a skinned mesh: the object's transform is the import's placement.
        EXPECT_EQ(object.transform.translation, glm::vec3(0.0f));
        const std::vector<Vertex> posed = deform_vertices(rest, object.mesh.data->deformation, object.pose);
        const float degrees = 90.0f * t;
        for (std::size_t v = 0; v < rest.size(); ++v) {
            const glm::vec3 p = rest[v].position;
            const glm::vec3 want = p.y >= 1.5f ? bent_top(p, degrees) : p.y <= 0.5f ? p : posed[v].position;
            EXPECT_LT(glm::length(posed[v].position - want), 1e-5f) << "t " << t << " vertex " << v;
            EXPECT_NEAR(glm::length(posed[v].normal), 1.0f, 1e-5f);
        }
        // The top ring's normals turn with it.
        const std::size_t top = rest.size() - kCylinderSegments;
        const glm::vec3 turned = bent_top(rest[top].normal + glm::vec3(0, 1, 0), degrees) - glm::vec3(0, 1, 0);
        EXPECT_LT(glm::length(posed[top].normal - glm::normalize(turned)), 1e-5f);
        // The posed bounds hold every posed vertex.
        const Bounds b = object.local_bounds();
        for (const Vertex& v : posed) {
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(v.position, b.min - 1e-5f)));
            EXPECT_TRUE(glm::all(glm::lessThanEqual(v.position, b.max + 1e-5f)));
        }
    }
    // At 90 degrees the tip points along -X: the scene's bounds reach x = -1 (the top ring's far side).
    scene.animate(1.0f, 0);
    EXPECT_LT(scene.bounds().min.x, -0.99f);
    // The rest pose (no clip) is the bind pose.
    scene.animate(0.7f, -1);
    const std::vector<Vertex> bind = deform_vertices(rest, object.mesh.data->deformation, object.pose);
    for (std::size_t v = 0; v < rest.size(); ++v) EXPECT_LT(glm::length(bind[v].position - rest[v].position), 1e-5f);
}

TEST(AnimationPose, CubicSplineLiftMovesTheWholeCylinder) {
    Scene scene = load("lift", skinned_cylinder());
    const SceneObject& object = scene.objects[0];
    scene.animate(1.0f, 1);  // halfway through 2 s: smoothstep 0.5 -> 0.5 up
    const std::vector<Vertex> posed =
        deform_vertices(object.mesh.data->vertices, object.mesh.data->deformation, object.pose);
    for (std::size_t v = 0; v < posed.size(); ++v)
        EXPECT_NEAR(posed[v].position.y - object.mesh.data->vertices[v].position.y, 0.5f, 1e-5f);
}

TEST(AnimationPose, MorphTargetsUseMeshWeightsThenTheClip) {
    Scene scene = load("morph", morph_quad());
    const SceneObject& object = scene.objects[0];
    const MeshDeformation& d = object.mesh.data->deformation;
    EXPECT_EQ(d.target_count, 2u);
    EXPECT_FALSE(d.normal_deltas.empty());
    auto corner = [&](std::size_t v) {
        return deform_vertices(object.mesh.data->vertices, d, object.pose)[v].position;
    };
    scene.animate(0.0f, -1);  // no clip: the mesh's weights [0.5, 0]
    EXPECT_LT(glm::length(corner(2) - glm::vec3(1.0f, 1.5f, 0.0f)), 1e-6f);
    scene.animate(0.5f, 0);  // STEP: still the first key's [0, 0]
    EXPECT_LT(glm::length(corner(2) - glm::vec3(1.0f, 1.0f, 0.0f)), 1e-6f);
    scene.animate(1.0f, 0);  // [1, 1]
    EXPECT_LT(glm::length(corner(2) - glm::vec3(1.5f, 2.0f, 0.0f)), 1e-6f);
    EXPECT_LT(glm::length(corner(0) - glm::vec3(0.0f)), 1e-6f);
    const Bounds b = object.local_bounds();
    EXPECT_GE(b.max.x, 1.5f);
    EXPECT_GE(b.max.y, 2.0f);
}

// Both instances share one geometry and, bound to the same skin, get the same joints (each draws its own buffer:
// tests/gl/deform_test.cpp TwoInstancesDrawTheirOwnPoses).
TEST(AnimationPose, TwoInstancesOfOneSkinnedMeshShareItsGeometryAndSkin) {
    GltfWriter w = skinned_cylinder();
    w.doc()["nodes"].push_back({{"name", "second"}, {"mesh", 0}, {"skin", 0}});
    w.doc()["scenes"][0]["nodes"].push_back(3);
    Scene scene = load("two", w);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].mesh.data, scene.objects[1].mesh.data);  // one geometry, two poses
    scene.animate(1.0f, 0);
    EXPECT_EQ(scene.objects[0].pose, scene.objects[1].pose);  // the same skin: the same joints
}

TEST(AnimationInput, BadChannelsAndSamplersAreWarnedWithTheirPathAndTheRestPlays) {
    GltfWriter w = skinned_cylinder();
    auto& anim = w.doc()["animations"][0];
    anim["channels"].push_back({{"sampler", 0}, {"target", {{"node", 99}, {"path", "rotation"}}}});
    anim["channels"].push_back({{"sampler", 7}, {"target", {{"node", 2}, {"path", "rotation"}}}});
    anim["channels"].push_back({{"sampler", 0}, {"target", {{"node", 2}, {"path", "translation"}}}});  // VEC4 out
    const GltfModel m = load_gltf_from_memory(w.gltf_embedded(), "bad.gltf", ".");
    const std::string text = all(m.diagnostics);
    EXPECT_NE(text.find("/animations/0/channels/1/target/node: node 99 does not exist"), std::string::npos) << text;
    EXPECT_NE(text.find("/animations/0/channels/2/sampler"), std::string::npos) << text;
    EXPECT_NE(text.find("/animations/0/channels/3: output has"), std::string::npos) << text;
    EXPECT_EQ(m.animations[0].channels.size(), 1u);  // the good one plays

    GltfWriter decreasing = skinned_cylinder();
    const int times = decreasing.add_floats({1.0f, 0.5f}, "SCALAR");
    decreasing.doc()["animations"][0]["samplers"][0]["input"] = times;
    const GltfModel d = load_gltf_from_memory(decreasing.gltf_embedded(), "times.gltf", ".");
    EXPECT_NE(all(d.diagnostics).find("/animations/0/samplers/0/input: key times must be finite and increasing"),
              std::string::npos)
        << all(d.diagnostics);
}

TEST(AnimationInput, MorphWeightsCountAndMissingSkinAreWarned) {
    GltfWriter w = morph_quad();
    w.doc()["meshes"][0]["weights"] = {0.5};
    const GltfModel m = load_gltf_from_memory(w.gltf_embedded(), "weights.gltf", ".");
    EXPECT_NE(all(m.diagnostics).find("/meshes/0/weights: 1 weights for 2 morph targets"), std::string::npos)
        << all(m.diagnostics);

    GltfWriter noskin = skinned_cylinder();
    noskin.doc()["nodes"][0].erase("skin");
    Scene scene = load("noskin", noskin);
    EXPECT_NE(all(scene.diagnostics).find("has JOINTS_0 but the node has no skin"), std::string::npos)
        << all(scene.diagnostics);
}

// A chain of 100,000 nodes above a skinned mesh's joint: posing walks it without recursion (no stack overflow), and
// a cycle in the hierarchy is cut where it closes.
TEST(AnimationInput, DeepChainsAndCyclesPose) {
    GltfWriter w = skinned_cylinder();
    auto& nodes = w.doc()["nodes"];
    const int first = int(nodes.size()), depth = 100000;
    for (int k = 0; k < depth; ++k) {
        nlohmann::json n = {{"translation", {0.0, 2e-5, 0.0}}};
        n["children"] = {k + 1 < depth ? first + k + 1 : 1};  // the last one holds "root"
        nodes.push_back(n);
    }
    w.doc()["scenes"][0]["nodes"] = {0, first};
    Scene scene = load("deep", w);
    scene.animate(1.0f, 0);
    const auto& joints = scene.objects.at(0).pose.joint_matrices;
    ASSERT_EQ(joints.size(), 2u);
    EXPECT_NEAR(joints[0][3][1], 2.0f, 0.01f);  // root lifted by 100,000 x 2e-5 (float sums: within 0.01)

    GltfWriter cyclic = skinned_cylinder();
    cyclic.doc()["nodes"][2]["children"] = {1};  // tip -> root -> tip
    Scene looped = load("cycle", cyclic);
    looped.animate(0.5f, 0);
    for (const glm::mat4& m : looped.objects.at(0).pose.joint_matrices)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(m[c][r]));
}

TEST(AnimationInput, ClipChoiceByIndexNameOrNoneAndAnErrorListingThem) {
    Scene scene = load("choice", skinned_cylinder());
    EXPECT_EQ(choose_clip(scene, ""), 0);
    EXPECT_EQ(choose_clip(scene, "1"), 1);
    EXPECT_EQ(choose_clip(scene, "lift"), 1);
    EXPECT_EQ(choose_clip(scene, "none"), -1);
    try {
        choose_clip(scene, "walk");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("0 \"bend\", 1 \"lift\""), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace lucerna::test
