// glTF entry points: tinygltf parses JSON/GLB and buffers; we check the version and extensions, decode images with
// our image_io, then hand over to the material, mesh and node stages (gltf_internal.hpp).
#include "assets/gltf_loader.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "assets/gltf_internal.hpp"
#include "assets/gltf_schema.hpp"
#include "assets/image_io.hpp"
#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

// Extensions whose meaning we implement.
const std::set<std::string> kSupported = {
    "KHR_lights_punctual",     "KHR_texture_transform",     "KHR_materials_emissive_strength", "KHR_materials_unlit",
    "KHR_materials_ior",       "KHR_materials_specular",    "KHR_materials_clearcoat",         "KHR_mesh_quantization",
    "EXT_meshopt_compression", "KHR_draco_mesh_compression"};

// tinygltf calls this for data-URI images (bytes decoded from base64) and for buffer-view images (bytes straight
// from the buffer, their range unchecked). We keep data-URI bytes for our own decoder and read buffer views
// ourselves after checking their range.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes && size > 0) {
        image->image.assign(bytes, bytes + size);
        image->as_is = true;
    }
    return true;
}

std::string trim_lines(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    for (char& ch : s)
        if (ch == '\n') ch = ';';
    return s;
}

std::string percent_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

void check_version(const tinygltf::Model& model, const std::string& file) {
    const std::string& v = model.asset.version;
    if (v.empty()) throw Error(file, 0, "/asset/version: missing (not a glTF 2.0 file)");
    if (v.rfind("2.", 0) != 0) throw Error(file, 0, "/asset/version: glTF " + v + " is not supported (needs 2.x)");
}

void check_extensions(const tinygltf::Model& model, const std::string& file, GltfModel& out) {
    out.extensions_used = model.extensionsUsed;
    out.extensions_required = model.extensionsRequired;
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i)
        if (!kSupported.count(model.extensionsRequired[i]))
            throw Error(file, 0,
                        "/extensionsRequired/" + std::to_string(i) + ": required extension " +
                            model.extensionsRequired[i] + " is not supported");
    std::string unsupported;
    for (const std::string& e : model.extensionsUsed)
        if (!kSupported.count(e)) unsupported += (unsupported.empty() ? "" : ", ") + e;
    if (!unsupported.empty())
        out.diagnostics.warn(file, 0, "/extensionsUsed: unsupported extensions ignored: " + unsupported);
}

void read_images(const tinygltf::Model& model, const std::string& file, const std::filesystem::path& base_dir,
                 const GltfLoadOptions& options, GltfModel& out) {
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& src = model.images[i];
        const std::string where = "/images/" + std::to_string(i);
        GltfImage img;
        img.mime_type = src.mimeType;
        img.name = !src.name.empty() ? src.name : !src.uri.empty() ? src.uri : "image " + std::to_string(i);
        Diagnostics why;
        std::optional<Image> decoded;
        if (src.bufferView >= 0) {
            img.embedded = true;
            const auto bad = [&](const std::string& m) { out.diagnostics.warn(file, 0, where + ": " + m); };
            if (std::size_t(src.bufferView) >= model.bufferViews.size()) {
                bad("bufferView " + std::to_string(src.bufferView) + " does not exist");
            } else {
                const tinygltf::BufferView& view = model.bufferViews[std::size_t(src.bufferView)];
                const std::vector<unsigned char>* data =
                    view.buffer >= 0 && std::size_t(view.buffer) < model.buffers.size()
                        ? &model.buffers[std::size_t(view.buffer)].data
                        : nullptr;
                if (!data || view.byteOffset > data->size() || view.byteLength > data->size() - view.byteOffset)
                    bad("bufferView " + std::to_string(src.bufferView) + " lies outside its buffer");
                else if (options.decode_images)
                    decoded = load_image_from_memory(data->data() + view.byteOffset, view.byteLength, img.name, why);
            }
        } else if (!src.image.empty()) {  // data URI, bytes kept by keep_image_bytes
            img.embedded = true;
            if (options.decode_images)
                decoded = load_image_from_memory(src.image.data(), src.image.size(), img.name, why);
        } else if (!src.uri.empty()) {
            img.uri = src.uri;
            if (src.uri.rfind("data:", 0) == 0) {
                img.embedded = true;
                img.uri.clear();
                why.warn(img.name, 0, "data URI could not be decoded");
            } else {
                img.path = (base_dir / percent_decode(src.uri)).lexically_normal().string();
                if (options.decode_images) decoded = load_image(img.path, why);
            }
        } else {
            why.warn(img.name, 0, "image has neither uri nor bufferView");
        }
        for (const Diagnostic& d : why.items())
            out.diagnostics.warn(file, 0, where + ": " + d.message + " (" + d.file + "); using the placeholder");
        img.image = std::move(decoded);
        out.images.push_back(std::move(img));
    }
}

}  // namespace

bool is_gltf_path(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return ext == ".gltf" || ext == ".glb";
}

GltfModel load_gltf_from_memory(const std::string& bytes, const std::string& name,
                                const std::filesystem::path& base_dir, const GltfLoadOptions& options) {
    if (bytes.size() > std::size_t(std::numeric_limits<unsigned int>::max()))
        throw Error(name, 0, "file too large: glTF files are limited to 4 GiB");
    // Required extensions and schema types first: tinygltf would fail later with a less telling message (a Draco
    // file's accessors have no bufferView) or read a value of the wrong type as absent.
    const std::vector<std::string> schema = gltf::check_schema(gltf::json_text(bytes), name, kSupported);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keep_image_bytes, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool glb = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    const std::string prepared = gltf::prepare_draco_json(bytes);
    bool ok = false;
    try {
        const std::string dir = base_dir.empty() ? std::string(".") : base_dir.string();
        ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                               reinterpret_cast<const unsigned char*>(prepared.data()),
                                               static_cast<unsigned int>(prepared.size()), dir)
                 : loader.LoadASCIIFromString(&model, &err, &warn, prepared.data(),
                                              static_cast<unsigned int>(prepared.size()), dir);
    } catch (const std::exception& e) {
        throw Error(name, 0, std::string("cannot parse glTF: ") + e.what());
    }
    if (!ok) {
        // tinygltf refuses some values of the wrong type itself (a `samplers` element that is no object): what the
        // schema check found follows its message.
        std::string found;
        for (std::size_t i = 0; i < schema.size() && i < 4; ++i) found += (i ? "; " : "") + schema[i];
        // gltfpack -c writes a fallback buffer without a uri, which tinygltf accepts only in a .glb.
        if (!glb && err.find("'uri' is missing") != std::string::npos &&
            bytes.find("EXT_meshopt_compression") != std::string::npos)
            throw Error(name, 0,
                        "EXT_meshopt_compression: the fallback buffer has no uri, which is read only from .glb files "
                        "(write it as .glb, e.g. gltfpack -c -i model.obj -o model.glb)");
        if (schema.size() > 4) found += "; " + std::to_string(schema.size() - 4) + " more";
        throw Error(name, 0,
                    "cannot parse glTF: " + (err.empty() ? std::string("unknown error") : trim_lines(err)) +
                        (found.empty() ? "" : " (schema: " + found + ")"));
    }

    GltfModel out;
    out.source = name;
    for (const std::string& problem : schema) out.diagnostics.warn(name, 0, problem);
    std::istringstream warnings(warn);
    for (std::string line; std::getline(warnings, line);)
        if (!line.empty()) out.diagnostics.warn(name, 0, "tinygltf: " + line);
    check_version(model, name);
    check_extensions(model, name, out);
    gltf::decode_meshopt(model, name);
    gltf::decode_draco(model, name);
    read_images(model, name, base_dir, options, out);
    const gltf::Context context{model, name, out, options};
    gltf::read_materials(context);
    gltf::read_meshes(context);
    gltf::read_nodes_cameras_lights(context);
    gltf::read_skins_animations(context);
    if (!schema.empty()) {
        // A schema violation that leaves nothing to draw (the only mesh's `primitives` not an array) is an error,
        // not a black picture.
        std::size_t triangles = 0;
        for (const GltfMesh& mesh : out.meshes) triangles += mesh.data.triangle_count();
        if (triangles == 0) throw Error(name, 0, schema.front() + " (nothing left to draw)");
    }
    return out;
}

GltfModel load_gltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path.string(), 0, std::filesystem::exists(path, ec) ? "not a file" : "file not found");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in) throw Error(path.string(), 0, "cannot read file");
    return load_gltf_from_memory(ss.str(), path.string(), path.parent_path(), options);
}

}  // namespace lucerna
