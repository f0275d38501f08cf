#pragma once
// The glTF loader's stages (private to src/assets/gltf_*.cpp). Each reads the tinygltf model and fills part of the
// GltfModel; errors throw lucerna::Error naming the file and JSON path, problems we can live with are warnings.
#include <string>

#include "assets/gltf_loader.hpp"

namespace tinygltf {
class Model;
}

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
void read_materials(const Context& c);             // gltf_materials.cpp (needs images read first)
void read_meshes(const Context& c);                // gltf_meshes.cpp
void read_nodes_cameras_lights(const Context& c);  // gltf_nodes.cpp

}  // namespace lucerna::gltf
