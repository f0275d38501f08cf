// A hand-written subset of the glTF 2.0 JSON schema: the types of the properties our loader reads.
#include "assets/gltf_schema.hpp"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

using json = nlohmann::json;

std::uint32_t le32(const std::string& b, std::size_t at) {
    return std::uint32_t(std::uint8_t(b[at])) | std::uint32_t(std::uint8_t(b[at + 1])) << 8 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 16 | std::uint32_t(std::uint8_t(b[at + 3])) << 24;
}

// What a value is, for "got ...": a short description, the value itself for numbers.
std::string describe(const json& v) {
    switch (v.type()) {
        case json::value_t::null:
            return "null";
        case json::value_t::boolean:
            return v.get<bool>() ? "true" : "false";
        case json::value_t::string:
            return "a string";
        case json::value_t::array:
            return "an array";
        case json::value_t::object:
            return "an object";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float:
            return v.dump();
        default:
            return "something else";
    }
}

class Checker {
public:
    std::vector<std::string> problems;

    void bad(const std::string& path, const char* expected, const json& got) {
        problems.push_back(path + ": expected " + expected + ", got " + describe(got) + "; ignored");
    }

    // o[key] when it is there and of the expected kind; a problem when it is there and is not.
    const json* object(const json& o, const char* key, const std::string& path) {
        const json* v = find(o, key);
        if (!v || v->is_object()) return v;
        bad(path + "/" + key, "an object", *v);
        return nullptr;
    }
    const json* array(const json& o, const char* key, const std::string& path) {
        const json* v = find(o, key);
        if (!v || v->is_array()) return v;
        bad(path + "/" + key, "an array", *v);
        return nullptr;
    }
    void uint(const json& o, const char* key, const std::string& path) {
        if (const json* v = find(o, key)) check_uint(*v, path + "/" + key);
    }
    void number(const json& o, const char* key, const std::string& path) {
        const json* v = find(o, key);
        if (v && !v->is_number()) bad(path + "/" + key, "a number", *v);
    }
    void boolean(const json& o, const char* key, const std::string& path) {
        const json* v = find(o, key);
        if (v && !v->is_boolean()) bad(path + "/" + key, "a boolean", *v);
    }
    void string(const json& o, const char* key, const std::string& path) {
        const json* v = find(o, key);
        if (v && !v->is_string()) bad(path + "/" + key, "a string", *v);
    }
    void numbers(const json& o, const char* key, const std::string& path) {
        if (const json* a = array(o, key, path))
            for (std::size_t i = 0; i < a->size(); ++i)
                if (!(*a)[i].is_number()) bad(path + "/" + key + "/" + std::to_string(i), "a number", (*a)[i]);
    }
    void uints(const json& o, const char* key, const std::string& path) {
        if (const json* a = array(o, key, path))
            for (std::size_t i = 0; i < a->size(); ++i) check_uint((*a)[i], path + "/" + key + "/" + std::to_string(i));
    }
    void strings(const json& o, const char* key, const std::string& path) {
        if (const json* a = array(o, key, path))
            for (std::size_t i = 0; i < a->size(); ++i)
                if (!(*a)[i].is_string()) bad(path + "/" + key + "/" + std::to_string(i), "a string", (*a)[i]);
    }
    // An array of objects, each handed to `each` with its path.
    template <typename Each>
    void objects(const json& o, const char* key, const std::string& path, Each each) {
        const json* a = array(o, key, path);
        if (!a) return;
        for (std::size_t i = 0; i < a->size(); ++i) {
            const std::string at = path + "/" + key + "/" + std::to_string(i);
            if ((*a)[i].is_object()) {
                string((*a)[i], "name", at);
                extensions((*a)[i], at);
                each((*a)[i], at);
            } else
                bad(at, "an object", (*a)[i]);
        }
    }

    // `extensions` is an object of objects (one per extension).
    void extensions(const json& o, const std::string& path) {
        if (const json* e = object(o, "extensions", path))
            for (const auto& [name, value] : e->items())
                if (!value.is_object()) bad(path + "/extensions/" + name, "an object", value);
    }

    void texture_info(const json& o, const char* key, const std::string& path) {
        const json* t = object(o, key, path);
        if (!t) return;
        const std::string at = path + "/" + key;
        extensions(*t, at);
        uint(*t, "index", at);
        uint(*t, "texCoord", at);
        number(*t, "scale", at);
        number(*t, "strength", at);
    }

    void document(const json& doc) {
        const std::string root;
        object(doc, "asset", root);
        extensions(doc, root);
        uint(doc, "scene", root);
        objects(doc, "accessors", root, [&](const json& a, const std::string& at) {
            uint(a, "bufferView", at);
            uint(a, "byteOffset", at);
            uint(a, "componentType", at);
            boolean(a, "normalized", at);
            uint(a, "count", at);
            string(a, "type", at);
            numbers(a, "max", at);
            numbers(a, "min", at);
            if (const json* s = object(a, "sparse", at)) {
                const std::string sp = at + "/sparse";
                uint(*s, "count", sp);
                if (const json* i = object(*s, "indices", sp)) {
                    uint(*i, "bufferView", sp + "/indices");
                    uint(*i, "byteOffset", sp + "/indices");
                    uint(*i, "componentType", sp + "/indices");
                }
                if (const json* v = object(*s, "values", sp)) {
                    uint(*v, "bufferView", sp + "/values");
                    uint(*v, "byteOffset", sp + "/values");
                }
            }
        });
        objects(doc, "buffers", root, [&](const json& b, const std::string& at) {
            string(b, "uri", at);
            uint(b, "byteLength", at);
        });
        objects(doc, "bufferViews", root, [&](const json& v, const std::string& at) {
            uint(v, "buffer", at);
            uint(v, "byteOffset", at);
            uint(v, "byteLength", at);
            uint(v, "byteStride", at);
            uint(v, "target", at);
        });
        objects(doc, "meshes", root, [&](const json& m, const std::string& at) {
            objects(m, "primitives", at, [&](const json& p, const std::string& pat) {
                if (const json* attributes = object(p, "attributes", pat))
                    for (const auto& [name, value] : attributes->items())
                        check_uint(value, pat + "/attributes/" + name);
                uint(p, "indices", pat);
                uint(p, "material", pat);
                uint(p, "mode", pat);
                objects(p, "targets", pat, [](const json&, const std::string&) {});
            });
            numbers(m, "weights", at);
        });
        objects(doc, "materials", root, [&](const json& m, const std::string& at) {
            if (const json* pbr = object(m, "pbrMetallicRoughness", at)) {
                const std::string pat = at + "/pbrMetallicRoughness";
                numbers(*pbr, "baseColorFactor", pat);
                texture_info(*pbr, "baseColorTexture", pat);
                number(*pbr, "metallicFactor", pat);
                number(*pbr, "roughnessFactor", pat);
                texture_info(*pbr, "metallicRoughnessTexture", pat);
            }
            texture_info(m, "normalTexture", at);
            texture_info(m, "occlusionTexture", at);
            texture_info(m, "emissiveTexture", at);
            numbers(m, "emissiveFactor", at);
            string(m, "alphaMode", at);
            number(m, "alphaCutoff", at);
            boolean(m, "doubleSided", at);
        });
        objects(doc, "textures", root, [&](const json& t, const std::string& at) {
            uint(t, "sampler", at);
            uint(t, "source", at);
        });
        objects(doc, "images", root, [&](const json& i, const std::string& at) {
            string(i, "uri", at);
            string(i, "mimeType", at);
            uint(i, "bufferView", at);
        });
        objects(doc, "samplers", root, [&](const json& s, const std::string& at) {
            uint(s, "magFilter", at);
            uint(s, "minFilter", at);
            uint(s, "wrapS", at);
            uint(s, "wrapT", at);
        });
        objects(doc, "nodes", root, [&](const json& n, const std::string& at) {
            uint(n, "camera", at);
            uints(n, "children", at);
            uint(n, "mesh", at);
            uint(n, "skin", at);
            numbers(n, "matrix", at);
            numbers(n, "rotation", at);
            numbers(n, "scale", at);
            numbers(n, "translation", at);
            numbers(n, "weights", at);
        });
        objects(doc, "scenes", root, [&](const json& s, const std::string& at) { uints(s, "nodes", at); });
        objects(doc, "cameras", root, [&](const json& c, const std::string& at) {
            string(c, "type", at);
            for (const char* kind : {"perspective", "orthographic"})
                if (const json* p = object(c, kind, at))
                    for (const char* key : {"aspectRatio", "yfov", "xmag", "ymag", "zfar", "znear"})
                        number(*p, key, at + "/" + kind);
        });
        objects(doc, "animations", root, [](const json&, const std::string&) {});
        objects(doc, "skins", root, [](const json&, const std::string&) {});
    }

private:
    static const json* find(const json& o, const char* key) {
        const auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    void check_uint(const json& v, const std::string& path) {
        if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
            bad(path, "an unsigned integer", v);
    }
};

}  // namespace

std::string_view json_text(const std::string& bytes) {
    if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return bytes;
    // .glb: 12-byte header, then the first chunk (length, type "JSON", data).
    if (bytes.size() < 20 || bytes.compare(16, 4, "JSON") != 0) return {};
    const std::size_t length = le32(bytes, 12);
    if (length > bytes.size() - 20) return {};
    return std::string_view(bytes).substr(20, length);
}

std::vector<std::string> check_schema(std::string_view text, const std::string& file,
                                      const std::set<std::string>& supported) {
    const json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return {};
    Checker check;
    check.strings(doc, "extensionsRequired", "");
    check.strings(doc, "extensionsUsed", "");
    if (const auto it = doc.find("extensionsRequired"); it != doc.end() && it->is_array())
        for (std::size_t i = 0; i < it->size(); ++i) {
            const json& e = (*it)[i];
            if (e.is_string() && !supported.count(e.get<std::string>()))
                throw Error(file, 0,
                            "/extensionsRequired/" + std::to_string(i) + ": required extension " +
                                e.get<std::string>() + " is not supported");
        }
    check.document(doc);
    return std::move(check.problems);
}

}  // namespace lucerna::gltf
