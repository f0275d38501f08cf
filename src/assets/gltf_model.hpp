#pragma once
// What a glTF 2.0 file holds, at the assets level (CPU only): one MeshData per glTF mesh with ONE MaterialSet PER
// PRIMITIVE (one vertex and one index buffer per mesh), the file's materials, decoded images, the node hierarchy,
// cameras and KHR_lights_punctual lights. Coordinates are glTF's (right-handed, +Y up, metres); UVs are flipped to
// our v-up convention at load (v' = 1 - v) so images stay bottom-up like OBJ textures.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "assets/mesh_data.hpp"
#include "core/diagnostics.hpp"
#include "core/image.hpp"

namespace lucerna {

// One glTF image. Texture slots of the materials point here with TextureMap::image.
struct GltfImage {
    std::string name;            // the image's name, else its uri, else "image N"
    std::string uri;             // as written ("" for buffer-view and data-URI images)
    std::string path;            // resolved external file ("" when embedded)
    std::string mime_type;       // as written
    bool embedded = false;       // data URI or buffer view
    std::optional<Image> image;  // decoded RGBA8, bottom row first; nullopt: failed (warned) -> placeholder_image()
};

// How a primitive became a material set (for `info` and tests).
struct GltfPrimitiveInfo {
    int mode = 4;  // glTF mode: 0 points, 1 lines, 2 loop, 3 strip (sets of Primitive::Points/Lines), 4-6 triangles
    int set = -1;  // index into GltfMesh::data.sets; -1 when skipped
    int material = -1;     // index into GltfModel::materials (the default material's index when absent)
    bool indexed = false;  // had an `indices` accessor
    bool normals_supplied = false;
    bool tangents_supplied = false;
    bool tangents_generated = false;      // MikkTSpace (normal-mapped material, no TANGENT)
    std::vector<std::string> attributes;  // attribute names present
};

struct GltfMesh {
    std::string name;
    MeshData data;  // data.materials[i] is a copy of GltfModel::materials[material_indices[i]]
    std::vector<int> material_indices;
    std::vector<GltfPrimitiveInfo> primitives;  // one per glTF primitive, in order
};

struct GltfNode {
    std::string name;
    glm::mat4 local{1.0f};  // `matrix`, else T * R * S
    // The TRS parts (identity for a `matrix` node: the spec forbids animating those), which animations replace.
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    bool has_matrix = false;
    int mesh = -1;
    int skin = -1;
    std::vector<float> weights;  // morph target weights of this instance (empty: the mesh's own)
    int camera = -1;
    int light = -1;  // KHR_lights_punctual
    std::vector<int> children;
};

// A skin: the joints (nodes) a skinned mesh's JOINTS_n index, and their inverse bind matrices.
struct GltfSkin {
    std::string name;
    std::vector<int> joints;
    std::vector<glm::mat4> inverse_bind;  // one per joint (identity when the file gives none)
};

// One keyframe track: `times` (seconds, increasing) and `components` floats per key in `values` (three times that
// for CUBICSPLINE: in-tangent, value, out-tangent per key).
struct GltfAnimationSampler {
    enum class Interpolation { Linear, Step, CubicSpline };
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;
    std::vector<float> values;
    int components = 0;
};

struct GltfAnimationChannel {
    enum class Path { Translation, Rotation, Scale, Weights };
    int node = -1;
    Path path = Path::Translation;
    int sampler = -1;  // into GltfAnimation::samplers
};

struct GltfAnimation {
    std::string name;  // as written, else "animation N"
    std::vector<GltfAnimationSampler> samplers;
    std::vector<GltfAnimationChannel> channels;  // only usable ones (bad references are warned and dropped)
    float duration = 0.0f;                       // the last key time of any sampler
};

struct GltfCamera {
    enum class Type { Perspective, Orthographic };
    std::string name;
    Type type = Type::Perspective;
    float yfov = 0.8f;          // radians (perspective)
    float aspect_ratio = 0.0f;  // 0: use the viewport's
    float znear = 0.1f;
    float zfar = 0.0f;               // 0: infinite (perspective only)
    float xmag = 1.0f, ymag = 1.0f;  // orthographic half extents
};

// KHR_lights_punctual: point, spot (a cone with the spec's smooth falloff) and directional lights.
struct GltfLight {
    enum class Type { Point, Directional, Spot };
    std::string name;
    Type type = Type::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // candela (point/spot) or lux (directional), as written
    float range = 0.0f;      // as written; 0 = not given (infinite in glTF)
    // Where the point light's window reaches zero (it falls off as 1/d^2 inside): `range` when given, else the
    // distance at which intensity * max(color) / d^2 falls to 1/256 (below half an 8-bit step of display white):
    // sqrt(256 * intensity * max(color)). glTF says "infinite" without a range; the culled modes need a finite one.
    float radius = 0.0f;
    float inner_cone = 0.0f, outer_cone = 0.785398f;  // spot only, radians
};

struct GltfModel {
    std::string source;
    std::vector<GltfMesh> meshes;
    std::vector<Material> materials;  // the file's, then one default material if a primitive has none
    std::vector<GltfImage> images;
    std::vector<GltfNode> nodes;
    std::vector<int> roots;  // root nodes: the default scene's, else scenes[0]'s, else every parentless node
    std::vector<GltfCamera> cameras;
    std::vector<GltfLight> lights;
    std::vector<GltfSkin> skins;
    std::vector<GltfAnimation> animations;
    std::vector<std::string> extensions_used;
    std::vector<std::string> extensions_required;
    Diagnostics diagnostics;
};

// One placement of something in world space, from walking the hierarchy.
struct GltfInstance {
    int node = -1;
    int index = -1;  // mesh, camera or light index
    glm::mat4 world{1.0f};
};
struct GltfFlattened {
    std::vector<GltfInstance> meshes, cameras, lights;
};

// Walks the hierarchy from `model.roots` (depth first, children in order), composing local matrices. A node reached
// twice (a cycle, or a node with two parents) is not entered again; each case adds a warning naming the node's JSON
// path to `diagnostics`.
GltfFlattened flatten_nodes(const GltfModel& model, Diagnostics& diagnostics);

// T * R * S, as glTF composes a node's parts.
glm::mat4 trs_matrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale);

}  // namespace lucerna
