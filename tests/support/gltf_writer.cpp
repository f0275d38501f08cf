#include "support/gltf_writer.hpp"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "scene/scene_loader.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {

namespace {

std::size_t type_size(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    return 16;
}

void append_u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xffu);
}

}  // namespace

std::string base64(const std::uint8_t* data, std::size_t size) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < size; i += 3) {
        const std::uint32_t n = std::uint32_t(data[i]) << 16 | (i + 1 < size ? std::uint32_t(data[i + 1]) << 8 : 0) |
                                (i + 2 < size ? data[i + 2] : 0);
        out += k[(n >> 18) & 63];
        out += k[(n >> 12) & 63];
        out += i + 1 < size ? k[(n >> 6) & 63] : '=';
        out += i + 2 < size ? k[n & 63] : '=';
    }
    return out;
}

std::vector<std::uint8_t> png_bytes(const Image& image) {
    std::vector<std::uint8_t> out;
    const int stride = image.width * image.channels;
    // Image rows are bottom-up; PNG rows top-down: start at the last row with a negative stride.
    const std::uint8_t* last = image.pixels.data() + std::size_t(image.height - 1) * std::size_t(stride);
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            auto* v = static_cast<std::vector<std::uint8_t>*>(ctx);
            v->insert(v->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
        },
        &out, image.width, image.height, image.channels, last, -stride);
    return out;
}

Image checker_image(int w, int h, int cell, const std::uint8_t a[4], const std::uint8_t b[4]) {
    Image img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) std::memcpy(img.at(x, y), ((x / cell + y / cell) % 2) ? b : a, 4);
    return img;
}

GltfWriter::GltfWriter() {
    doc_["asset"] = {{"version", "2.0"}, {"generator", "lucerna tests"}};
}

int GltfWriter::add(const char* array, nlohmann::json value) {
    doc_[array].push_back(std::move(value));
    return int(doc_[array].size()) - 1;
}

int GltfWriter::add_view(const void* data, std::size_t size, std::size_t stride) {
    while (bin_.size() % 4) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    bin_.insert(bin_.end(), static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (stride) v["byteStride"] = stride;
    return add("bufferViews", v);
}

int GltfWriter::add_accessor(int view, int component_type, std::size_t count, const std::string& type, bool normalized,
                             std::size_t byte_offset) {
    nlohmann::json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (byte_offset) a["byteOffset"] = byte_offset;
    if (normalized) a["normalized"] = true;
    return add("accessors", a);
}

int GltfWriter::add_floats(const std::vector<float>& values, const std::string& type, bool with_bounds) {
    const std::size_t n = type_size(type);
    const int a = add_accessor(add_view(values.data(), values.size() * 4), 5126, values.size() / n, type);
    if (with_bounds && !values.empty()) {
        std::vector<float> lo(values.begin(), values.begin() + std::ptrdiff_t(n)), hi = lo;
        for (std::size_t i = 0; i < values.size(); ++i) {
            lo[i % n] = std::min(lo[i % n], values[i]);
            hi[i % n] = std::max(hi[i % n], values[i]);
        }
        doc_["accessors"][std::size_t(a)]["min"] = lo;
        doc_["accessors"][std::size_t(a)]["max"] = hi;
    }
    return a;
}

int GltfWriter::add_indices(const std::vector<std::uint32_t>& indices, int component_type) {
    std::vector<std::uint8_t> bytes;
    const std::size_t size = component_type == 5121 ? 1 : component_type == 5123 ? 2 : 4;
    for (std::uint32_t i : indices)
        for (std::size_t b = 0; b < size; ++b) bytes.push_back(std::uint8_t(i >> (8 * b)));
    return add_accessor(add_view(bytes.data(), bytes.size()), component_type, indices.size(), "SCALAR");
}

int GltfWriter::add_png_image(const Image& image, bool as_buffer_view) {
    const std::vector<std::uint8_t> png = png_bytes(image);
    if (as_buffer_view)
        return add("images", {{"bufferView", add_view(png.data(), png.size())}, {"mimeType", "image/png"}});
    return add("images", {{"uri", "data:image/png;base64," + base64(png.data(), png.size())}});
}

int GltfWriter::add_image_uri(const std::string& uri) {
    return add("images", {{"uri", uri}});
}

int GltfWriter::add_texture(int image, int sampler) {
    nlohmann::json t = {{"source", image}};
    if (sampler >= 0) t["sampler"] = sampler;
    return add("textures", t);
}

// The document with the binary buffer as buffer 0, before any buffers a test added to doc()["buffers"].
nlohmann::json GltfWriter::with_buffer(nlohmann::json bin) const {
    nlohmann::json d = doc_;
    if (bin_.empty()) return d;
    nlohmann::json buffers = nlohmann::json::array({std::move(bin)});
    if (doc_.contains("buffers"))
        for (const auto& extra : doc_["buffers"]) buffers.push_back(extra);
    d["buffers"] = std::move(buffers);
    return d;
}

std::string GltfWriter::gltf_embedded() const {
    return with_buffer({{"byteLength", bin_.size()},
                        {"uri", "data:application/octet-stream;base64," + base64(bin_.data(), bin_.size())}})
        .dump(1);
}

std::filesystem::path GltfWriter::write_gltf_bin(const std::filesystem::path& dir, const std::string& name) const {
    const nlohmann::json d = with_buffer({{"byteLength", bin_.size()}, {"uri", name + ".bin"}});
    std::filesystem::create_directories(dir);
    std::ofstream(dir / (name + ".bin"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bin_.data()), std::streamsize(bin_.size()));
    const auto path = dir / (name + ".gltf");
    std::ofstream(path, std::ios::binary) << d.dump(1);
    return path;
}

std::string GltfWriter::glb() const {
    std::string json = with_buffer({{"byteLength", bin_.size()}}).dump();
    while (json.size() % 4) json += ' ';
    std::string bin(bin_.begin(), bin_.end());
    while (bin.size() % 4) bin += '\0';
    std::string out = "glTF";
    append_u32(out, 2);
    append_u32(out, std::uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
    append_u32(out, std::uint32_t(json.size()));
    append_u32(out, 0x4E4F534Au);  // "JSON"
    out += json;
    if (!bin.empty()) {
        append_u32(out, std::uint32_t(bin.size()));
        append_u32(out, 0x004E4942u);  // "BIN\0"
        out += bin;
    }
    return out;
}

GltfWriter two_primitive_quad(bool images_in_buffer) {
    GltfWriter w;
    // Quad corners (0,0) (1,0) (1,1) (0,1), glTF UVs with v down: v = 1 - y.
    const std::vector<float> p0 = {0, 0, 0, 1, 0, 0, 1, 1, 0}, p1 = {0, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::vector<float> n3 = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::vector<float> uv0 = {0, 1, 1, 1, 1, 0}, uv1 = {0, 1, 1, 0, 0, 0};
    const std::uint8_t red[4] = {255, 0, 0, 255}, white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
    const int base_img = w.add_png_image(checker_image(4, 4, 2, red, white), images_in_buffer);
    const int normal_img = w.add_png_image(checker_image(2, 2, 1, flat, flat), images_in_buffer);
    const int sampler =
        w.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33648}});
    const int base_tex = w.add_texture(base_img, sampler), normal_tex = w.add_texture(normal_img);
    w.add("materials",
          {{"name", "textured"},
           {"pbrMetallicRoughness",
            {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}},
             {"metallicFactor", 0.25},
             {"roughnessFactor", 0.75},
             {"baseColorTexture",
              {{"index", base_tex},
               {"extensions",
                {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}, {"scale", {2.0, 3.0}}, {"rotation", 0.5}}}}}}}}},
           {"normalTexture", {{"index", normal_tex}, {"scale", 0.5}}}});
    w.add("materials", {{"name", "glowing"},
                        {"emissiveFactor", {1.0, 0.5, 0.0}},
                        {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}},
                        {"alphaMode", "MASK"},
                        {"alphaCutoff", 0.3},
                        {"doubleSided", true},
                        {"occlusionTexture", {{"index", normal_tex}, {"strength", 0.6}}},
                        {"pbrMetallicRoughness", {{"metallicRoughnessTexture", {{"index", base_tex}}}}}});
    w.doc()["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
    nlohmann::json prims = nlohmann::json::array();
    for (int i = 0; i < 2; ++i) {
        const auto& p = i == 0 ? p0 : p1;
        const auto& uv = i == 0 ? uv0 : uv1;
        prims.push_back({{"attributes",
                          {{"POSITION", w.add_floats(p, "VEC3", true)},
                           {"NORMAL", w.add_floats(n3, "VEC3")},
                           {"TEXCOORD_0", w.add_floats(uv, "VEC2")}}},
                         {"indices", w.add_indices({0, 1, 2}, 5123)},
                         {"material", i}});
    }
    w.add("meshes", {{"name", "quad"}, {"primitives", prims}});
    w.add("nodes", {{"name", "quad node"}, {"mesh", 0}});
    w.add("scenes", {{"nodes", {0}}});
    w.doc()["scene"] = 0;
    return w;
}

GltfWriter node_hierarchy() {
    GltfWriter w;
    const int pos = w.add_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    w.add("meshes", {{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}});
    const double s = std::sqrt(0.5);
    w.add("nodes", {{"name", "parent"},
                    {"translation", {1, 0, 0}},
                    {"rotation", {0, 0, s, s}},
                    {"scale", {2, 2, 2}},
                    {"children", {1}}});
    w.add("nodes", {{"name", "child"}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1}}, {"mesh", 0}});
    w.add("nodes", {{"name", "lone"}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}, {"mesh", 0}});
    w.add("scenes", {{"nodes", {0, 2}}});
    return w;
}

GltfWriter meshopt_quad(int stride_override, bool corrupt) {
    GltfWriter w = two_primitive_quad();
    const float positions[9] = {0, 0, 0, 1, 0, 0, 1, 1, 0};
    std::vector<unsigned char> vb(meshopt_encodeVertexBufferBound(3, 12)), ib(meshopt_encodeIndexBufferBound(3, 3));
    vb.resize(meshopt_encodeVertexBuffer(vb.data(), vb.size(), positions, 3, 12));
    const unsigned int indices[3] = {0, 1, 2};
    ib.resize(meshopt_encodeIndexBuffer(ib.data(), ib.size(), indices, 3));
    if (corrupt) vb[vb.size() / 2] ^= 0xFF, vb.resize(vb.size() - 3);
    const int vview = w.add_view(vb.data(), vb.size()), iview = w.add_view(ib.data(), ib.size());
    nlohmann::json& doc = w.doc();
    const int fallback = 1;  // after the writer's binary buffer (GltfWriter::add_view)
    doc["buffers"].push_back({{"byteLength", 64}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    auto compressed = [&](int source_view, std::size_t stride, std::size_t count, const char* mode) {
        const nlohmann::json src = doc["bufferViews"][std::size_t(source_view)];
        const std::size_t used_stride = stride_override ? std::size_t(stride_override) : stride;
        nlohmann::json ext = {{"buffer", 0},
                              {"byteOffset", src.value("byteOffset", 0)},
                              {"byteLength", src["byteLength"]},
                              {"byteStride", used_stride},
                              {"count", count},
                              {"mode", mode}};
        return w.add("bufferViews", {{"buffer", fallback},
                                     {"byteOffset", 0},
                                     {"byteLength", stride * count},
                                     {"extensions", {{"EXT_meshopt_compression", ext}}}});
    };
    const int pos_view = compressed(vview, 12, 3, "ATTRIBUTES");
    const int idx_view = compressed(iview, 2, 3, "TRIANGLES");
    nlohmann::json& prim = doc["meshes"][0]["primitives"][0];
    prim["attributes"]["POSITION"] = w.add("accessors", {{"bufferView", pos_view},
                                                         {"componentType", 5126},
                                                         {"count", 3},
                                                         {"type", "VEC3"},
                                                         {"min", {0, 0, 0}},
                                                         {"max", {1, 1, 0}}});
    prim["indices"] =
        w.add("accessors", {{"bufferView", idx_view}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
    doc["extensionsUsed"].push_back("EXT_meshopt_compression");
    doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    return w;
}

std::string draco_quad(bool corrupt, bool glb) {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(1);
    const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    const float p0[3] = {0, 0, 0}, p1[3] = {1, 0, 0}, p2[3] = {1, 1, 0};
    const float t0[2] = {0, 1}, t1[2] = {1, 1}, t2[2] = {1, 0};
    builder.SetAttributeValuesForFace(pos, draco::FaceIndex(0), p0, p1, p2);
    builder.SetAttributeValuesForFace(uv, draco::FaceIndex(0), t0, t1, t2);
    const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetSpeedOptions(10, 10);
    draco::EncoderBuffer out;
    if (!encoder.EncodeMeshToBuffer(*mesh, &out).ok()) return {};
    std::vector<char> bytes(out.data(), out.data() + out.size());
    if (corrupt) bytes.resize(bytes.size() / 2);
    GltfWriter w = two_primitive_quad();
    const int view = w.add_view(bytes.data(), bytes.size());
    nlohmann::json& doc = w.doc();
    const int positions = w.add(
        "accessors", {{"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}});
    const int uvs = w.add("accessors", {{"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
    const int indices = w.add("accessors", {{"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
    nlohmann::json& prim = doc["meshes"][0]["primitives"][0];
    prim["attributes"] = {{"POSITION", positions}, {"TEXCOORD_0", uvs}};
    prim["indices"] = indices;
    prim["extensions"]["KHR_draco_mesh_compression"] = {
        {"bufferView", view},
        {"attributes",
         {{"POSITION", mesh->attribute(pos)->unique_id()}, {"TEXCOORD_0", mesh->attribute(uv)->unique_id()}}}};
    doc["extensionsUsed"].push_back("KHR_draco_mesh_compression");
    doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    return glb ? w.glb() : w.gltf_embedded();
}

GltfWriter skinned_cylinder() {
    GltfWriter w;
    std::vector<float> positions, normals, weights;
    std::vector<std::uint8_t> joints;
    for (int r = 0; r < kCylinderRings; ++r) {
        const float y = 2.0f * float(r) / float(kCylinderRings - 1);
        const float tip = std::clamp(y - 0.5f, 0.0f, 1.0f);
        for (int k = 0; k < kCylinderSegments; ++k) {
            const float a = 6.2831853f * float(k) / float(kCylinderSegments);
            positions.insert(positions.end(), {0.25f * std::cos(a), y, -0.25f * std::sin(a)});
            normals.insert(normals.end(), {std::cos(a), 0.0f, -std::sin(a)});
            joints.insert(joints.end(), {0, 1, 0, 0});
            weights.insert(weights.end(), {1.0f - tip, tip, 0.0f, 0.0f});
        }
    }
    std::vector<std::uint32_t> indices;
    for (int r = 0; r + 1 < kCylinderRings; ++r)
        for (int k = 0; k < kCylinderSegments; ++k) {
            const auto a = std::uint32_t(r * kCylinderSegments + k);
            const auto b = std::uint32_t(r * kCylinderSegments + (k + 1) % kCylinderSegments);
            const auto c = a + kCylinderSegments, d = b + kCylinderSegments;
            indices.insert(indices.end(), {a, b, d, a, d, c});
        }
    const int pos = w.add_floats(positions, "VEC3", true);
    const int nrm = w.add_floats(normals, "VEC3");
    const int jnt = w.add_accessor(w.add_view(joints.data(), joints.size()), 5121, joints.size() / 4, "VEC4");
    const int wgt = w.add_floats(weights, "VEC4");
    const int idx = w.add_indices(indices);
    w.add("materials",
          {{"name", "cylinder"},
           {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.5, 0.3, 1.0}}, {"metallicFactor", 0.0}}}});
    w.add("meshes", {{"name", "cylinder"},
                     {"primitives",
                      {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}},
                        {"indices", idx},
                        {"material", 0}}}}});
    const int ibm = w.add_floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                                  1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                                 "MAT4");
    w.add("nodes", {{"name", "cylinder"}, {"mesh", 0}, {"skin", 0}, {"translation", {5, 0, 0}}});
    w.add("nodes", {{"name", "root"}, {"children", {2}}});
    w.add("nodes", {{"name", "tip"}, {"translation", {0, 1, 0}}});
    w.add("skins", {{"joints", {1, 2}}, {"inverseBindMatrices", ibm}});
    w.add("scenes", {{"nodes", {0, 1}}});
    const float s = std::sqrt(0.5f);
    const int bend_in = w.add_floats({0.0f, 1.0f}, "SCALAR");
    const int bend_out = w.add_floats({0, 0, 0, 1, 0, 0, s, s}, "VEC4");
    w.add("animations", {{"name", "bend"},
                         {"samplers", {{{"input", bend_in}, {"output", bend_out}, {"interpolation", "LINEAR"}}}},
                         {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}});
    const int lift_in = w.add_floats({0.0f, 2.0f}, "SCALAR");
    // CUBICSPLINE: in-tangent, value, out-tangent per key.
    const int lift_out = w.add_floats({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3");
    w.add("animations", {{"name", "lift"},
                         {"samplers", {{{"input", lift_in}, {"output", lift_out}, {"interpolation", "CUBICSPLINE"}}}},
                         {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}});
    return w;
}

GltfWriter morph_quad() {
    GltfWriter w;
    const int pos = w.add_floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", true);
    const int nrm = w.add_floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int lift = w.add_floats({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0}, "VEC3", true);
    const int push = w.add_floats({0, 0, 0, 0.5f, 0, 0, 0.5f, 0, 0, 0, 0, 0}, "VEC3", true);
    const int zero = w.add_floats(std::vector<float>(12, 0.0f), "VEC3");
    const int idx = w.add_indices({0, 1, 2, 0, 2, 3});
    w.add("materials", {{"name", "quad"}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}, {"doubleSided", true}});
    w.add("meshes", {{"name", "quad"},
                     {"primitives",
                      {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}},
                        {"indices", idx},
                        {"material", 0},
                        {"targets", {{{"POSITION", lift}}, {{"POSITION", push}, {"NORMAL", zero}}}}}}},
                     {"weights", {0.5, 0.0}}});
    w.add("nodes", {{"name", "quad"}, {"mesh", 0}});
    w.add("scenes", {{"nodes", {0}}});
    const int in = w.add_floats({0.0f, 1.0f}, "SCALAR");
    const int out = w.add_floats({0, 0, 1, 1}, "SCALAR");
    w.add("animations", {{"name", "grow"},
                         {"samplers", {{{"input", in}, {"output", out}, {"interpolation", "STEP"}}}},
                         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
    return w;
}

GltfWriter vertex_colour_quad(bool lit, bool texcoord1_checker, bool scale_instead) {
    GltfWriter w;
    const int pos = w.add_floats({-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0}, "VEC3", true);
    const int nrm = w.add_floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int uv0 = w.add_floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");  // glTF v runs down
    const int uv1 = w.add_floats({0, 2, 2, 2, 2, 0, 0, 0}, "VEC2");
    std::vector<std::uint8_t> colours = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    if (texcoord1_checker) colours.assign(16, 255);
    const int col = w.add_accessor(w.add_view(colours.data(), colours.size()), 5121, 4, "VEC4", true);
    const int idx = w.add_indices({0, 1, 2, 0, 2, 3});
    nlohmann::json material = {{"name", "colour"},
                               {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}}};
    if (!lit) material["extensions"] = {{"KHR_materials_unlit", nlohmann::json::object()}};
    if (texcoord1_checker) {
        const std::uint8_t blue[4] = {30, 60, 200, 255}, white[4] = {255, 255, 255, 255};
        const int image = w.add_png_image(checker_image(2, 2, 1, blue, white), true);
        const int sampler = w.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
        nlohmann::json info = {{"index", w.add_texture(image, sampler)}};
        if (scale_instead)
            info["extensions"] = {{"KHR_texture_transform", {{"scale", {2.0, 2.0}}}}};
        else
            info["texCoord"] = 1;
        material["pbrMetallicRoughness"]["baseColorTexture"] = info;
    }
    w.add("materials", material);
    w.add("meshes",
          {{"primitives",
            {{{"attributes",
               {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}, {"COLOR_0", col}}},
              {"indices", idx},
              {"material", 0}}}}});
    w.add("nodes", {{"mesh", 0}});
    w.add("scenes", {{"nodes", {0}}});
    w.doc()["extensionsUsed"] = {"KHR_materials_unlit", "KHR_texture_transform"};
    return w;
}

Scene load_written_gltf(const std::string& name, const GltfWriter& w, AssetCache& assets) {
    const auto dir = temp_dir("gltf_" + name);
    write_file(dir / (name + ".gltf"), w.gltf_embedded());
    return load_scene(dir / (name + ".gltf"), assets);
}

}  // namespace lucerna::test
