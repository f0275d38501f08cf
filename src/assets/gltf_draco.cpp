// KHR_draco_mesh_compression: primitives whose attributes and indices are one Draco-encoded buffer view. Decoded with
// Debian's libdraco into buffers of their own, and the primitive's accessors pointed at them (as FLOAT attributes and
// UNSIGNED_INT indices), before anything reads accessors. Not tinygltf's TINYGLTF_ENABLE_DRACO: it indexes views and
// copies faces without checking them. tinygltf refuses index accessors without a bufferView, which Draco's have, so
// prepare_draco_json gives them the compressed view first (decode_draco replaces it).
#include <draco/compression/decode.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "assets/gltf_internal.hpp"
#include "assets/gltf_schema.hpp"
#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

constexpr std::size_t kMaxDracoPoints = std::size_t(1) << 24;

void append_u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xFFu);
}

int new_view(tinygltf::Model& model, std::vector<unsigned char> bytes) {
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    tinygltf::BufferView view;
    view.buffer = int(model.buffers.size());
    view.byteOffset = 0;
    view.byteLength = buffer.data.size();
    model.buffers.push_back(std::move(buffer));
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
}

}  // namespace

std::string prepare_draco_json(const std::string& bytes) {
    const std::string_view text = json_text(bytes);
    if (text.find("KHR_draco_mesh_compression") == std::string_view::npos) return bytes;
    nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded() || !doc.contains("meshes") || !doc["meshes"].is_array() || !doc.contains("accessors") ||
        !doc["accessors"].is_array())
        return bytes;
    bool changed = false;
    for (auto& mesh : doc["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (auto& p : mesh["primitives"]) {
            if (!p.is_object() || !p.contains("extensions") || !p["extensions"].is_object()) continue;
            const auto ext = p["extensions"].find("KHR_draco_mesh_compression");
            if (ext == p["extensions"].end() || !ext->is_object() || !ext->contains("bufferView")) continue;
            const nlohmann::json view = (*ext)["bufferView"];
            if (!p.contains("indices") || !p["indices"].is_number_unsigned()) continue;
            const std::size_t a = p["indices"].get<std::size_t>();
            if (a < doc["accessors"].size() && doc["accessors"][a].is_object() &&
                !doc["accessors"][a].contains("bufferView")) {
                doc["accessors"][a]["bufferView"] = view;
                changed = true;
            }
        }
    }
    if (!changed) return bytes;
    std::string json = doc.dump();
    if (bytes.compare(0, 4, "glTF") != 0) return json;
    // A .glb: the same container with the new JSON chunk (padded with spaces) and every other chunk as it was.
    while (json.size() % 4) json += ' ';
    const std::size_t old_end = 20 + text.size() + (4 - text.size() % 4) % 4;
    const std::string rest = old_end <= bytes.size() ? bytes.substr(old_end) : std::string();
    std::string out = "glTF";
    append_u32(out, 2);
    append_u32(out, std::uint32_t(12 + 8 + json.size() + rest.size()));
    append_u32(out, std::uint32_t(json.size()));
    append_u32(out, 0x4E4F534Au);  // "JSON"
    return out + json + rest;
}

void decode_draco(tinygltf::Model& model, const std::string& file) {
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (std::size_t pi = 0; pi < model.meshes[m].primitives.size(); ++pi) {
            tinygltf::Primitive& p = model.meshes[m].primitives[pi];
            const auto it = p.extensions.find("KHR_draco_mesh_compression");
            if (it == p.extensions.end()) continue;
            const std::string where = "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(pi) +
                                      "/extensions/KHR_draco_mesh_compression";
            auto fail = [&](const std::string& what) { throw Error(file, 0, where + ": " + what); };
            const tinygltf::Value& ext = it->second;
            if (!ext.IsObject() || !ext.Get("bufferView").IsNumber() || !ext.Get("attributes").IsObject())
                fail("expected bufferView and attributes");
            const int view_index = ext.Get("bufferView").GetNumberAsInt();
            if (view_index < 0 || std::size_t(view_index) >= model.bufferViews.size())
                fail("bufferView " + std::to_string(view_index) + " does not exist");
            const tinygltf::BufferView& view = model.bufferViews[std::size_t(view_index)];
            if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
                fail("the bufferView's buffer does not exist");
            const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
            if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
                fail("the compressed bytes lie outside their buffer");
            draco::DecoderBuffer in;
            in.Init(reinterpret_cast<const char*>(data.data() + view.byteOffset), view.byteLength);
            draco::Decoder decoder;
            auto decoded = decoder.DecodeMeshFromBuffer(&in);
            if (!decoded.ok()) fail("cannot decode the Draco data: " + decoded.status().error_msg_string());
            const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
            const std::size_t points = mesh->num_points(), faces = mesh->num_faces();
            if (points == 0 || faces == 0 || points > kMaxDracoPoints) fail("the Draco mesh is empty or too large");

            // Indices: three per face, as UNSIGNED_INT.
            if (p.indices < 0 || std::size_t(p.indices) >= model.accessors.size()) fail("the primitive has no indices");
            std::vector<unsigned char> index_bytes(faces * 3 * 4);
            for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t v = mesh->face(f)[k].value();
                    std::memcpy(index_bytes.data() + (std::size_t(f.value()) * 3 + std::size_t(k)) * 4, &v, 4);
                }
            tinygltf::Accessor& indices = model.accessors[std::size_t(p.indices)];
            indices.bufferView = new_view(model, std::move(index_bytes));
            indices.byteOffset = 0;
            indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            indices.count = faces * 3;
            indices.sparse.isSparse = false;

            // Attributes: every one the extension names, as floats (normalized integers mapped as glTF maps them).
            for (const std::string& name : ext.Get("attributes").Keys()) {
                const tinygltf::Value& id = ext.Get("attributes").Get(name);
                const auto attribute = p.attributes.find(name);
                if (attribute == p.attributes.end() || attribute->second < 0 ||
                    std::size_t(attribute->second) >= model.accessors.size())
                    fail("attributes/" + name + ": the primitive has no such accessor");
                const draco::PointAttribute* source =
                    id.IsNumber() ? mesh->GetAttributeByUniqueId(std::uint32_t(id.GetNumberAsInt())) : nullptr;
                if (!source) fail("attributes/" + name + ": no Draco attribute with that id");
                tinygltf::Accessor& accessor = model.accessors[std::size_t(attribute->second)];
                const int components = tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type));
                if (components < 1 || components > 4 || source->num_components() < 1)
                    fail("attributes/" + name + ": unsupported type");
                std::vector<unsigned char> bytes(points * std::size_t(components) * 4);
                float value[4] = {0, 0, 0, 0};
                for (draco::PointIndex i(0); i < mesh->num_points(); ++i) {
                    if (!source->ConvertValue<float>(source->mapped_index(i), std::int8_t(components), value))
                        fail("attributes/" + name + ": cannot convert value " + std::to_string(i.value()));
                    std::memcpy(bytes.data() + std::size_t(i.value()) * std::size_t(components) * 4, value,
                                std::size_t(components) * 4);
                }
                accessor.bufferView = new_view(model, std::move(bytes));
                accessor.byteOffset = 0;
                accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
                accessor.normalized = false;
                accessor.count = points;
                accessor.sparse.isSparse = false;
            }
        }
}

}  // namespace lucerna::gltf
