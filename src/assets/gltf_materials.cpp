// glTF materials -> lucerna::Material (metallic-roughness), with texture slots, samplers and KHR_texture_transform.
#include <algorithm>
#include <cmath>

#include "assets/gltf_internal.hpp"
#include "assets/tinygltf_config.hpp"

namespace lucerna::gltf {

namespace {

bool finite(double v) {
    return std::isfinite(v);
}

// A factor in [lo, hi]: out-of-range or non-finite values warn and fall back.
float factor(const Context& c, const std::string& where, double v, double fallback, double lo, double hi) {
    if (!finite(v)) {
        c.warn(where, "not a finite number; using " + std::to_string(fallback));
        return float(fallback);
    }
    if (v < lo || v > hi) {
        c.warn(where,
               std::to_string(v) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]; clamped");
        return float(std::clamp(v, lo, hi));
    }
    return float(v);
}

template <int N>
bool read_vec(const Context& c, const std::string& where, const std::vector<double>& v, float (&out)[N]) {
    if (v.empty()) return false;
    if (v.size() != std::size_t(N)) {
        c.warn(where, "needs " + std::to_string(N) + " numbers, has " + std::to_string(v.size()) + "; ignored");
        return false;
    }
    for (double x : v)
        if (!finite(x)) {
            c.warn(where, "has a non-finite number; ignored");
            return false;
        }
    for (int i = 0; i < N; ++i) out[i] = float(v[std::size_t(i)]);
    return true;
}

WrapMode wrap(const Context& c, const std::string& where, int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT:
        case -1:
            return WrapMode::Repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return WrapMode::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return WrapMode::MirroredRepeat;
        default:
            c.warn(where, "unknown wrap mode " + std::to_string(mode) + "; using REPEAT");
            return WrapMode::Repeat;
    }
}

SamplerDesc sampler(const Context& c, int index, const std::string& where) {
    SamplerDesc s;
    if (index < 0) return s;
    if (std::size_t(index) >= c.model.samplers.size()) {
        c.warn(where, "sampler " + std::to_string(index) + " does not exist; using defaults");
        return s;
    }
    const tinygltf::Sampler& src = c.model.samplers[std::size_t(index)];
    const std::string path = "/samplers/" + std::to_string(index);
    s.wrap_s = wrap(c, path + "/wrapS", src.wrapS);
    s.wrap_t = wrap(c, path + "/wrapT", src.wrapT);
    if (src.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) s.mag_filter = TextureFilter::Nearest;
    switch (src.minFilter) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
            s.min_filter = TextureFilter::Nearest;
            s.mipmap_filter = MipmapFilter::None;
            break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR:
            s.mipmap_filter = MipmapFilter::None;
            break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            s.min_filter = TextureFilter::Nearest;
            s.mipmap_filter = MipmapFilter::Nearest;
            break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            s.mipmap_filter = MipmapFilter::Nearest;
            break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
            s.min_filter = TextureFilter::Nearest;
            break;
        default:  // LINEAR_MIPMAP_LINEAR or undefined: trilinear
            break;
    }
    return s;
}

// One textureInfo (TextureInfo, NormalTextureInfo and OcclusionTextureInfo share these fields).
template <typename Info>
std::optional<TextureMap> texture(const Context& c, const Info& info, const std::string& where) {
    if (info.index < 0) return std::nullopt;
    if (std::size_t(info.index) >= c.model.textures.size()) {
        c.warn(where + "/index", "texture " + std::to_string(info.index) + " does not exist; slot left empty");
        return std::nullopt;
    }
    const tinygltf::Texture& tex = c.model.textures[std::size_t(info.index)];
    const std::string tex_path = "/textures/" + std::to_string(info.index);
    if (tex.source < 0 || std::size_t(tex.source) >= c.out.images.size()) {
        c.warn(tex_path + "/source", "image " + std::to_string(tex.source) + " does not exist; slot left empty");
        return std::nullopt;
    }
    TextureMap map;
    map.gltf_uv = true;
    map.image = tex.source;
    const GltfImage& img = c.out.images[std::size_t(tex.source)];
    map.name = img.uri.empty() ? img.name : img.uri;
    map.path = img.path;
    map.texcoord = std::max(0, info.texCoord);
    map.sampler = sampler(c, tex.sampler, tex_path + "/sampler");
    map.clamp = map.sampler.wrap_s == WrapMode::ClampToEdge && map.sampler.wrap_t == WrapMode::ClampToEdge;
    auto ext = info.extensions.find("KHR_texture_transform");
    if (ext != info.extensions.end() && ext->second.IsObject()) {
        const tinygltf::Value& t = ext->second;
        const std::string tpath = where + "/extensions/KHR_texture_transform";
        auto vec2 = [&](const char* key, glm::vec2& out) {
            if (!t.Has(key)) return;
            const tinygltf::Value& v = t.Get(key);
            if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber() ||
                !finite(v.Get(0).GetNumberAsDouble()) || !finite(v.Get(1).GetNumberAsDouble())) {
                c.warn(tpath + "/" + key, "needs 2 finite numbers; ignored");
                return;
            }
            out = glm::vec2(float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble()));
        };
        vec2("offset", map.offset);
        vec2("scale", map.scale);
        if (t.Has("rotation")) {
            const tinygltf::Value& r = t.Get("rotation");
            if (r.IsNumber() && finite(r.GetNumberAsDouble()))
                map.rotation = float(r.GetNumberAsDouble());
            else
                c.warn(tpath + "/rotation", "needs a finite number; ignored");
        }
        if (t.Has("texCoord") && t.Get("texCoord").IsNumber())
            map.texcoord = std::max(0, t.Get("texCoord").GetNumberAsInt());
    }
    if (map.texcoord > 1) {
        c.warn(where + "/texCoord", "TEXCOORD_" + std::to_string(map.texcoord) +
                                        " is not read (TEXCOORD_0 and 1 are); the texture uses TEXCOORD_0");
        map.texcoord = 0;
    }
    return map;
}

AlphaMode alpha_mode(const Context& c, const std::string& where, const std::string& mode) {
    if (mode.empty() || mode == "OPAQUE") return AlphaMode::Opaque;
    if (mode == "MASK") return AlphaMode::Mask;
    if (mode == "BLEND") return AlphaMode::Blend;
    c.warn(where, "unknown alphaMode \"" + mode + "\"; using OPAQUE");
    return AlphaMode::Opaque;
}

// A texture info written inside an extension (a JSON object: index, texCoord, extensions), as tinygltf's type.
std::optional<TextureMap> extension_texture(const Context& c, const tinygltf::Value& v, const std::string& where) {
    if (!v.IsObject()) {
        c.warn(where, "needs an object; ignored");
        return std::nullopt;
    }
    tinygltf::TextureInfo info;
    if (v.Has("index") && v.Get("index").IsNumber()) info.index = v.Get("index").GetNumberAsInt();
    if (v.Has("texCoord") && v.Get("texCoord").IsNumber()) info.texCoord = v.Get("texCoord").GetNumberAsInt();
    if (v.Has("extensions") && v.Get("extensions").IsObject())
        for (const std::string& key : v.Get("extensions").Keys()) info.extensions[key] = v.Get("extensions").Get(key);
    if (info.index < 0) c.warn(where + "/index", "missing; slot left empty");
    return texture(c, info, where);
}

// Extension maps read their set's uvs as they are (the material's UV transforms hold five slots): a transform on
// one is warned and dropped, so what is drawn is what `info` reports.
void drop_transforms(const Context& c, const std::string& at, const char* what,
                     std::initializer_list<std::optional<TextureMap>*> maps) {
    for (auto* map : maps)
        if (*map &&
            ((*map)->scale != glm::vec2(1.0f) || (*map)->offset != glm::vec2(0.0f) || (*map)->rotation != 0.0f)) {
            c.warn(at, std::string("KHR_texture_transform on the ") + what + " textures is not applied");
            (*map)->scale = glm::vec2(1.0f), (*map)->offset = glm::vec2(0.0f), (*map)->rotation = 0.0f;
        }
}

// KHR_materials_ior (ior >= 1) and KHR_materials_specular (factor, colour factor, their textures).
void read_ior_specular(const Context& c, const tinygltf::Material& src, const std::string& where, Material& m) {
    if (auto e = src.extensions.find("KHR_materials_ior"); e != src.extensions.end() && e->second.Has("ior")) {
        const std::string at = where + "/extensions/KHR_materials_ior/ior";
        const tinygltf::Value& v = e->second.Get("ior");
        const double ior = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
        if (finite(ior) && ior >= 1.0 && ior <= 10.0)
            m.ior = float(ior);
        else
            c.warn(at, "needs a number in [1, 10]; 1.5 used");
    }
    auto e = src.extensions.find("KHR_materials_specular");
    if (e == src.extensions.end() || !e->second.IsObject()) return;
    const tinygltf::Value& s = e->second;
    const std::string at = where + "/extensions/KHR_materials_specular";
    if (s.Has("specularFactor")) {
        const tinygltf::Value& v = s.Get("specularFactor");
        m.specular_weight =
            v.IsNumber() ? factor(c, at + "/specularFactor", v.GetNumberAsDouble(), 1.0, 0.0, 1.0) : 1.0f;
    }
    if (s.Has("specularColorFactor")) {
        const tinygltf::Value& v = s.Get("specularColorFactor");
        bool ok = v.IsArray() && v.ArrayLen() == 3;
        for (int k = 0; ok && k < 3; ++k) ok = v.Get(k).IsNumber() && finite(v.Get(k).GetNumberAsDouble());
        if (ok)
            m.specular_color =
                glm::max(glm::vec3(float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble()),
                                   float(v.Get(2).GetNumberAsDouble())),
                         0.0f);
        else
            c.warn(at + "/specularColorFactor", "needs 3 finite numbers; white used");
    }
    if (s.Has("specularTexture"))
        m.specular_weight_map = extension_texture(c, s.Get("specularTexture"), at + "/specularTexture");
    if (s.Has("specularColorTexture"))
        m.specular_color_map = extension_texture(c, s.Get("specularColorTexture"), at + "/specularColorTexture");
    drop_transforms(c, at, "specular", {&m.specular_weight_map, &m.specular_color_map});
}

// The number at `key` of an extension object, if present: in [lo, hi], else warned and `fallback`.
float extension_factor(const Context& c, const tinygltf::Value& e, const std::string& at, const char* key,
                       double fallback, double lo, double hi) {
    if (!e.Has(key)) return float(fallback);
    const tinygltf::Value& v = e.Get(key);
    if (v.IsNumber()) return factor(c, at + "/" + key, v.GetNumberAsDouble(), fallback, lo, hi);
    c.warn(at + "/" + key, "needs a number; " + std::to_string(fallback) + " used");
    return float(fallback);
}

// KHR_materials_clearcoat: factor and roughness factor, their textures (R, G) and the coat's normal texture.
void read_clearcoat(const Context& c, const tinygltf::Material& src, const std::string& where, Material& m) {
    auto e = src.extensions.find("KHR_materials_clearcoat");
    if (e == src.extensions.end()) return;
    const std::string at = where + "/extensions/KHR_materials_clearcoat";
    const tinygltf::Value& v = e->second;
    if (!v.IsObject()) {
        c.warn(at, "needs an object; no clearcoat");
        return;
    }
    m.clearcoat = extension_factor(c, v, at, "clearcoatFactor", 0.0, 0.0, 1.0);
    m.clearcoat_roughness = extension_factor(c, v, at, "clearcoatRoughnessFactor", 0.0, 0.0, 1.0);
    if (v.Has("clearcoatTexture"))
        m.clearcoat_map = extension_texture(c, v.Get("clearcoatTexture"), at + "/clearcoatTexture");
    if (v.Has("clearcoatRoughnessTexture"))
        m.clearcoat_roughness_map =
            extension_texture(c, v.Get("clearcoatRoughnessTexture"), at + "/clearcoatRoughnessTexture");
    if (v.Has("clearcoatNormalTexture")) {
        const tinygltf::Value& n = v.Get("clearcoatNormalTexture");
        m.clearcoat_normal_map = extension_texture(c, n, at + "/clearcoatNormalTexture");
        if (m.clearcoat_normal_map && n.Has("scale"))
            m.clearcoat_normal_scale = extension_factor(c, n, at + "/clearcoatNormalTexture", "scale", 1.0, -1e6, 1e6);
    }
    drop_transforms(c, at, "clearcoat", {&m.clearcoat_map, &m.clearcoat_roughness_map, &m.clearcoat_normal_map});
}

}  // namespace

void read_materials(const Context& c) {
    for (std::size_t i = 0; i < c.model.materials.size(); ++i) {
        const tinygltf::Material& src = c.model.materials[i];
        const std::string where = "/materials/" + std::to_string(i);
        Material m;
        m.name = src.name.empty() ? "material " + std::to_string(i) : src.name;
        m.file = c.file;
        m.shading = ShadingModel::MetallicRoughness;
        const tinygltf::PbrMetallicRoughness& pbr = src.pbrMetallicRoughness;
        const std::string pbr_path = where + "/pbrMetallicRoughness";
        float base[4] = {1, 1, 1, 1};
        if (read_vec(c, pbr_path + "/baseColorFactor", pbr.baseColorFactor, base)) {
            for (float& b : base) b = std::clamp(b, 0.0f, 1.0f);
        }
        m.base_color = glm::vec4(base[0], base[1], base[2], base[3]);
        m.metallic = factor(c, pbr_path + "/metallicFactor", pbr.metallicFactor, 1.0, 0.0, 1.0);
        m.roughness = factor(c, pbr_path + "/roughnessFactor", pbr.roughnessFactor, 1.0, 0.0, 1.0);
        m.diffuse_map = texture(c, pbr.baseColorTexture, pbr_path + "/baseColorTexture");
        m.metallic_roughness_map = texture(c, pbr.metallicRoughnessTexture, pbr_path + "/metallicRoughnessTexture");
        m.normal_map = texture(c, src.normalTexture, where + "/normalTexture");
        if (m.normal_map) {
            m.bump_kind = BumpKind::NormalMap;  // glTF normal textures are always tangent-space normal maps
            m.normal_factor = factor(c, where + "/normalTexture/scale", src.normalTexture.scale, 1.0, -1e6, 1e6);
            m.normal_map->bump_multiplier = m.normal_factor;
        }
        m.occlusion_map = texture(c, src.occlusionTexture, where + "/occlusionTexture");
        if (m.occlusion_map)
            m.occlusion_strength =
                factor(c, where + "/occlusionTexture/strength", src.occlusionTexture.strength, 1.0, 0.0, 1.0);
        m.emissive_map = texture(c, src.emissiveTexture, where + "/emissiveTexture");
        float emissive[3] = {0, 0, 0};
        read_vec(c, where + "/emissiveFactor", src.emissiveFactor, emissive);
        m.emission = glm::clamp(glm::vec3(emissive[0], emissive[1], emissive[2]), 0.0f, 1.0f);
        auto strength = src.extensions.find("KHR_materials_emissive_strength");
        if (strength != src.extensions.end() && strength->second.Has("emissiveStrength")) {
            const tinygltf::Value& v = strength->second.Get("emissiveStrength");
            m.emissive_strength =
                v.IsNumber() ? factor(c, where + "/extensions/KHR_materials_emissive_strength/emissiveStrength",
                                      v.GetNumberAsDouble(), 1.0, 0.0, 1e6)
                             : 1.0f;
        }
        m.ior = 1.5f;  // glTF's, unless KHR_materials_ior says otherwise
        read_ior_specular(c, src, where, m);
        read_clearcoat(c, src, where, m);
        // KHR_materials_unlit: the base colour (factor x texture) as it is, no lighting; drawn forward in every mode.
        m.unlit = src.extensions.count("KHR_materials_unlit") > 0;
        m.alpha_mode = alpha_mode(c, where + "/alphaMode", src.alphaMode);
        m.alpha_cutoff = factor(c, where + "/alphaCutoff", src.alphaCutoff, 0.5, 0.0, 1.0);
        m.double_sided = src.doubleSided;
        // Blinn-Phong view of the same material (used until the renderer shades metallic-roughness).
        m.diffuse = glm::vec3(m.base_color);
        m.opacity = m.alpha_mode == AlphaMode::Blend ? m.base_color.a : 1.0f;
        // The dielectric F0 from the IOR and the specular colour (KHR_materials_ior, KHR_materials_specular).
        m.specular = glm::vec3(0.04f);
        const float r = (m.ior - 1.0f) / (m.ior + 1.0f);
        if (m.ior != 1.5f || m.specular_color != glm::vec3(1.0f))  // else exactly 0.04, as without the extensions
            m.dielectric_f0 = glm::min(glm::vec3(r * r) * m.specular_color, glm::vec3(1.0f));
        c.out.materials.push_back(std::move(m));
    }
}

}  // namespace lucerna::gltf
