#pragma once
// The glTF loader's stages (private to src/assets/gltf_*.cpp). Each reads the tinygltf model and fills part of the
// GltfModel; errors throw lucerna::Error naming the file and JSON path, problems we can live with are warnings.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "assets/gltf_loader.hpp"

namespace tinygltf {
class Model;
struct Mesh;
struct Primitive;
}  // namespace tinygltf

namespace lucerna::gltf {

struct Context {
    const tinygltf::Model& model;
    const std::string& file;  // for messages
    GltfModel& out;
    const GltfLoadOptions& options;
    void warn(const std::string& where, const std::string& message) const {
        out.diagnostics.warn(file, 0, where.empty() ? message : where + ": " + message);
    }
};

// EXT_meshopt_compression: decodes compressed buffer views into buffers of their own (gltf_meshopt.cpp).
void decode_meshopt(tinygltf::Model& model, const std::string& file);
// KHR_draco_mesh_compression (gltf_draco.cpp): the file's bytes with Draco index accessors given a bufferView, so
// tinygltf accepts them (returns `bytes` unchanged when there are none), and, after parsing, the decoding.
std::string prepare_draco_json(const std::string& bytes);
void decode_draco(tinygltf::Model& model, const std::string& file);
// A glTF mesh's skin weights (JOINTS_n/WEIGHTS_n) and morph targets, gathered primitive by primitive as the mesh
// builder appends vertices, into MeshData::deformation (gltf_deformation.cpp).
class DeformationBuilder {
public:
    DeformationBuilder(const Context& c, const tinygltf::Mesh& mesh, const std::string& where);
    // Primitive `p` (at JSON path `where`, `count` source vertices) appended vertices whose source vertices are
    // `origin` (one entry per appended vertex, in order).
    void add(const tinygltf::Primitive& p, const std::string& where, std::size_t count,
             const std::vector<std::uint32_t>& origin);
    void finish(MeshData& data);

private:
    const Context& c_;
    std::uint32_t influences_ = 0, targets_ = 0;
    bool target_normals_ = false, target_tangents_ = false;
    std::vector<std::uint32_t> joints_;                      // vertex-major, influences_ per vertex
    std::vector<float> weights_;                             // same
    std::vector<glm::vec3> positions_, normals_, tangents_;  // vertex-major, targets_ per vertex
    std::vector<float> default_weights_;
    std::size_t vertices_ = 0;
};

void read_materials(const Context& c);             // gltf_materials.cpp (needs images read first)
void read_meshes(const Context& c);                // gltf_meshes.cpp
void read_nodes_cameras_lights(const Context& c);  // gltf_nodes.cpp
void read_skins_animations(const Context& c);      // gltf_animation.cpp (after the nodes)

}  // namespace lucerna::gltf
