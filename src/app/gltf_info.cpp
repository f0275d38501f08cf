#include "app/gltf_info.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "assets/gltf_loader.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

using nlohmann::json;

const char* mode_name(int mode) {
    switch (mode) {
        case 0:
            return "points";
        case 1:
            return "lines";
        case 2:
            return "line loop";
        case 3:
            return "line strip";
        case 4:
            return "triangles";
        case 5:
            return "triangle strip";
        case 6:
            return "triangle fan";
        default:
            return "unknown";
    }
}
const char* wrap_name(WrapMode w) {
    return w == WrapMode::Repeat ? "repeat" : w == WrapMode::ClampToEdge ? "clamp" : "mirror";
}
const char* filter_name(TextureFilter f) {
    return f == TextureFilter::Nearest ? "nearest" : "linear";
}
const char* mip_name(MipmapFilter f) {
    return f == MipmapFilter::None ? "none" : f == MipmapFilter::Nearest ? "nearest" : "linear";
}
const char* alpha_name(AlphaMode a) {
    return a == AlphaMode::Opaque ? "OPAQUE" : a == AlphaMode::Mask ? "MASK" : "BLEND";
}
const char* tangent_source(const GltfPrimitiveInfo& p) {
    return p.tangents_supplied ? "supplied" : p.tangents_generated ? "mikktspace" : "none";
}

json vec(const glm::vec2& v) {
    return {v.x, v.y};
}
json vec(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
json vec(const glm::vec4& v) {
    return {v.x, v.y, v.z, v.w};
}
json mat(const glm::mat4& m) {
    json j = json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) j.push_back(m[c][r]);
    return j;  // column-major, as glTF writes matrices
}

struct Slot {
    const char* name;
    std::optional<TextureMap> Material::*map;
};
constexpr Slot kSlots[] = {{"base_color", &Material::diffuse_map},
                           {"metallic_roughness", &Material::metallic_roughness_map},
                           {"normal", &Material::normal_map},
                           {"occlusion", &Material::occlusion_map},
                           {"emissive", &Material::emissive_map},
                           {"specular_color", &Material::specular_color_map},
                           {"specular", &Material::specular_weight_map},
                           {"clearcoat", &Material::clearcoat_map},
                           {"clearcoat_roughness", &Material::clearcoat_roughness_map},
                           {"clearcoat_normal", &Material::clearcoat_normal_map}};

json texture_json(const GltfModel& m, const TextureMap& t) {
    json j = {{"image", t.image},
              {"name", t.name},
              {"path", t.path},
              {"texcoord", t.texcoord},
              {"offset", vec(t.offset)},
              {"scale", vec(t.scale)},
              {"rotation", t.rotation},
              {"sampler",
               {{"wrap_s", wrap_name(t.sampler.wrap_s)},
                {"wrap_t", wrap_name(t.sampler.wrap_t)},
                {"mag_filter", filter_name(t.sampler.mag_filter)},
                {"min_filter", filter_name(t.sampler.min_filter)},
                {"mipmap_filter", mip_name(t.sampler.mipmap_filter)},
                {"mipmaps", t.sampler.mipmaps()}}}};
    const bool loaded = t.image >= 0 && std::size_t(t.image) < m.images.size() && m.images[std::size_t(t.image)].image;
    j["loaded"] = loaded;
    return j;
}

json material_json(const GltfModel& m, std::size_t i) {
    const Material& mt = m.materials[i];
    json j = {{"index", i},
              {"name", mt.name},
              {"shading", mt.shading == ShadingModel::MetallicRoughness ? "metallic-roughness" : "blinn-phong"},
              {"base_color", vec(mt.base_color)},
              {"metallic", mt.metallic},
              {"roughness", mt.roughness},
              {"emissive", vec(mt.emission)},
              {"emissive_strength", mt.emissive_strength},
              {"normal_scale", mt.normal_factor},
              {"occlusion_strength", mt.occlusion_strength},
              {"alpha_mode", alpha_name(mt.alpha_mode)},
              {"alpha_cutoff", mt.alpha_cutoff},
              {"double_sided", mt.double_sided},
              {"ior", mt.ior},
              {"dielectric_f0", vec(mt.dielectric_f0)},
              {"specular_factor", mt.specular_weight},
              {"specular_color_factor", vec(mt.specular_color)},
              {"clearcoat", mt.clearcoat},
              {"clearcoat_roughness", mt.clearcoat_roughness},
              {"clearcoat_normal_scale", mt.clearcoat_normal_scale},
              {"drawn_forward", mt.has_forward_lobes() || mt.unlit ||
                                    glm::any(glm::greaterThan(mt.emission * mt.emissive_strength, glm::vec3(0.0f)))}};
    j["textures"] = json::object();
    for (const Slot& s : kSlots)
        if (const auto& t = mt.*s.map) j["textures"][s.name] = texture_json(m, *t);
    return j;
}

json to_json(const GltfModel& m, const GltfFlattened& flat, const Diagnostics& extra) {
    json j;
    j["file"] = m.source;
    j["extensions_used"] = m.extensions_used;
    j["extensions_required"] = m.extensions_required;
    std::size_t vertices = 0, triangles = 0, primitives = 0;
    for (const GltfMesh& mesh : m.meshes) {
        vertices += mesh.data.vertices.size();
        triangles += mesh.data.triangle_count();
        primitives += mesh.primitives.size();
    }
    j["totals"] = {{"nodes", m.nodes.size()},   {"meshes", m.meshes.size()},
                   {"primitives", primitives},  {"vertices", vertices},
                   {"triangles", triangles},    {"materials", m.materials.size()},
                   {"images", m.images.size()}, {"cameras", m.cameras.size()},
                   {"lights", m.lights.size()}, {"mesh_instances", flat.meshes.size()}};
    // World-space bounds of every mesh instance (each mesh's box through its instance's matrix).
    Bounds world;
    bool any = false;
    for (const GltfInstance& in : flat.meshes) {
        if (in.index < 0 || std::size_t(in.index) >= m.meshes.size()) continue;
        const MeshData& d = m.meshes[std::size_t(in.index)].data;
        if (d.vertices.empty()) continue;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 local((corner & 1) ? d.bounds.max.x : d.bounds.min.x,
                                  (corner & 2) ? d.bounds.max.y : d.bounds.min.y,
                                  (corner & 4) ? d.bounds.max.z : d.bounds.min.z);
            const glm::vec3 p = glm::vec3(in.world * glm::vec4(local, 1.0f));
            world.min = any ? glm::min(world.min, p) : p;
            world.max = any ? glm::max(world.max, p) : p;
            any = true;
        }
    }
    if (any) j["bounds"] = {{"min", vec(world.min)}, {"max", vec(world.max)}, {"size", vec(world.max - world.min)}};
    j["roots"] = m.roots;
    j["nodes"] = json::array();
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const GltfNode& n = m.nodes[i];
        j["nodes"].push_back({{"index", i},
                              {"name", n.name},
                              {"mesh", n.mesh},
                              {"camera", n.camera},
                              {"light", n.light},
                              {"children", n.children},
                              {"matrix", mat(n.local)}});
    }
    j["instances"] = json::array();
    for (const GltfInstance& in : flat.meshes)
        j["instances"].push_back({{"node", in.node}, {"mesh", in.index}, {"world_matrix", mat(in.world)}});
    j["meshes"] = json::array();
    for (std::size_t i = 0; i < m.meshes.size(); ++i) {
        const GltfMesh& mesh = m.meshes[i];
        const MeshData& d = mesh.data;
        json mj = {{"index", i},
                   {"name", mesh.name},
                   {"vertices", d.vertices.size()},
                   {"triangles", d.triangle_count()},
                   {"has_normals", d.has_normals},
                   {"has_uvs", d.has_uvs},
                   {"has_tangents", d.has_tangents},
                   {"bounds", {{"min", vec(d.bounds.min)}, {"max", vec(d.bounds.max)}}},
                   {"skin_influences", d.deformation.influences},
                   {"morph_targets", d.deformation.target_count}};
        mj["primitives"] = json::array();
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const GltfPrimitiveInfo& info = mesh.primitives[p];
            json pj = {{"index", p},
                       {"mode", mode_name(info.mode)},
                       {"indexed", info.indexed},
                       {"attributes", info.attributes},
                       {"material", info.material},
                       {"material_name", info.material >= 0 ? m.materials[std::size_t(info.material)].name : ""},
                       {"normals", info.normals_supplied ? "supplied" : "flat (computed)"},
                       {"tangents", tangent_source(info)},
                       {"set", info.set}};
            if (info.set >= 0) {
                const MaterialSet& s = d.sets[std::size_t(info.set)];
                pj["first_index"] = s.first_index;
                pj["index_count"] = s.index_count;
                pj["first_triangle"] = s.first_triangle();
                pj["triangle_count"] = s.triangle_count();
                pj["upper_limit"] = s.upper_limit();
            }
            mj["primitives"].push_back(pj);
        }
        j["meshes"].push_back(mj);
    }
    j["materials"] = json::array();
    for (std::size_t i = 0; i < m.materials.size(); ++i) j["materials"].push_back(material_json(m, i));
    j["images"] = json::array();
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        const GltfImage& img = m.images[i];
        json ij = {{"index", i},
                   {"name", img.name},
                   {"uri", img.uri},
                   {"path", img.path},
                   {"mime_type", img.mime_type},
                   {"embedded", img.embedded},
                   {"loaded", bool(img.image)}};
        if (img.image) {
            ij["width"] = img.image->width;
            ij["height"] = img.image->height;
        }
        j["images"].push_back(ij);
    }
    j["cameras"] = json::array();
    for (const GltfCamera& c : m.cameras)
        j["cameras"].push_back({{"name", c.name},
                                {"type", c.type == GltfCamera::Type::Perspective ? "perspective" : "orthographic"},
                                {"yfov", c.yfov},
                                {"aspect_ratio", c.aspect_ratio},
                                {"znear", c.znear},
                                {"zfar", c.zfar}});
    j["lights"] = json::array();
    for (const GltfLight& l : m.lights)
        j["lights"].push_back({{"name", l.name},
                               {"type", l.type == GltfLight::Type::Point         ? "point"
                                        : l.type == GltfLight::Type::Directional ? "directional"
                                                                                 : "spot"},
                               {"color", vec(l.color)},
                               {"intensity", l.intensity},
                               {"range", l.range},
                               {"radius", l.radius},
                               {"inner_cone", l.inner_cone},
                               {"outer_cone", l.outer_cone}});
    j["skins"] = json::array();
    for (const GltfSkin& s : m.skins) j["skins"].push_back({{"name", s.name}, {"joints", s.joints.size()}});
    j["animations"] = json::array();
    for (const GltfAnimation& a : m.animations)
        j["animations"].push_back({{"name", a.name},
                                   {"duration", a.duration},
                                   {"channels", a.channels.size()},
                                   {"samplers", a.samplers.size()}});
    j["warnings"] = json::array();
    for (const Diagnostics* ds : {&m.diagnostics, &extra})
        for (const auto& d : ds->items())
            j["warnings"].push_back({{"file", d.file}, {"line", d.line}, {"message", d.message}, {"text", d.text()}});
    return j;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
std::string vtext(const json& a) {
    std::string s;
    for (const auto& x : a) s += (s.empty() ? "" : " ") + num(x.get<double>());
    return s;
}

void print_table(const json& j, std::ostream& out) {
    const json& t = j["totals"];
    out << j["file"].get<std::string>() << "\n  nodes " << t["nodes"] << ", meshes " << t["meshes"] << ", primitives "
        << t["primitives"] << ", vertices " << t["vertices"] << ", triangles " << t["triangles"] << ", mesh instances "
        << t["mesh_instances"] << "\n";
    if (j.contains("bounds"))
        out << "  bounds (world, all instances) min " << vtext(j["bounds"]["min"]) << "  max "
            << vtext(j["bounds"]["max"]) << "  size " << vtext(j["bounds"]["size"]) << "\n";
    if (!j["extensions_used"].empty()) {
        out << "  extensions used:";
        for (const auto& e : j["extensions_used"]) out << " " << e.get<std::string>();
        out << "\n";
    }
    if (!j["extensions_required"].empty()) {
        out << "  extensions required:";
        for (const auto& e : j["extensions_required"]) out << " " << e.get<std::string>();
        out << "\n";
    }
    out << "\nNodes (" << j["nodes"].size() << "), roots " << j["roots"].dump() << "\n";
    for (const auto& n : j["nodes"]) {
        out << "  [" << n["index"] << "] " << n["name"].get<std::string>();
        if (n["mesh"] >= 0) out << "  mesh " << n["mesh"];
        if (n["camera"] >= 0) out << "  camera " << n["camera"];
        if (n["light"] >= 0) out << "  light " << n["light"];
        if (!n["children"].empty()) out << "  children " << n["children"].dump();
        out << "\n";
    }
    out << "\nMeshes (" << j["meshes"].size() << ")\n";
    for (const auto& m : j["meshes"]) {
        out << "  [" << m["index"] << "] " << m["name"].get<std::string>() << ": vertices " << m["vertices"]
            << ", triangles " << m["triangles"] << ", bounds min " << vtext(m["bounds"]["min"]) << "  max "
            << vtext(m["bounds"]["max"]) << "\n    prim  mode            set  first      count      upper      "
            << "tangents    material\n";
        for (const auto& p : m["primitives"]) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "    %-5d %-15s %-4d %-10s %-10s %-10s %-11s ", p["index"].get<int>(),
                          p["mode"].get<std::string>().c_str(), p["set"].get<int>(),
                          p.contains("first_triangle") ? std::to_string(p["first_triangle"].get<int>()).c_str() : "-",
                          p.contains("triangle_count") ? std::to_string(p["triangle_count"].get<int>()).c_str() : "-",
                          p.contains("upper_limit") ? std::to_string(p["upper_limit"].get<int>()).c_str() : "-",
                          p["tangents"].get<std::string>().c_str());
            out << buf << "[" << p["material"] << "] " << p["material_name"].get<std::string>() << "\n";
        }
    }
    out << "\nMaterials (" << j["materials"].size() << ")\n";
    for (const auto& m : j["materials"]) {
        out << "  [" << m["index"] << "] " << m["name"].get<std::string>() << "  (" << m["shading"].get<std::string>()
            << ")\n      base colour " << vtext(m["base_color"]) << "  metallic " << num(m["metallic"])
            << "  roughness " << num(m["roughness"]) << "\n      emissive " << vtext(m["emissive"]) << " x "
            << num(m["emissive_strength"]) << "  normal scale " << num(m["normal_scale"]) << "  occlusion strength "
            << num(m["occlusion_strength"]) << "\n      alpha " << m["alpha_mode"].get<std::string>();
        if (m["alpha_mode"] == "MASK") out << " cutoff " << num(m["alpha_cutoff"]);
        out << (m["double_sided"].get<bool>() ? "  double-sided" : "") << "\n";
        if (m["ior"] != 1.5 || m["specular_factor"] != 1.0 ||
            m["specular_color_factor"] != json::array({1.0, 1.0, 1.0}))
            out << "      ior " << num(m["ior"]) << "  specular " << num(m["specular_factor"]) << " colour "
                << vtext(m["specular_color_factor"]) << " -> dielectric F0 " << vtext(m["dielectric_f0"]) << "\n";
        if (m["clearcoat"] != 0.0)
            out << "      clearcoat " << num(m["clearcoat"]) << "  roughness " << num(m["clearcoat_roughness"])
                << "  normal scale " << num(m["clearcoat_normal_scale"]) << "\n";
        if (m["drawn_forward"].get<bool>())
            out << "      drawn forward in the deferred modes (the G-buffer cannot hold it)\n";
        for (const auto& [slot, tex] : m["textures"].items()) {
            const json& s = tex["sampler"];
            // An unnamed image is called "image N" already: its index is not printed twice.
            const std::string index = "image " + tex["image"].dump(), name = tex["name"].get<std::string>();
            out << "      " << slot << ": " << index << (name.empty() || name == index ? "" : " " + name) << "  uv"
                << tex["texcoord"] << " offset " << vtext(tex["offset"]) << " scale " << vtext(tex["scale"])
                << " rotation " << num(tex["rotation"]) << "  wrap s " << s["wrap_s"].get<std::string>() << " t "
                << s["wrap_t"].get<std::string>() << "  filter min " << s["min_filter"].get<std::string>() << " mag "
                << s["mag_filter"].get<std::string>() << " mip " << s["mipmap_filter"].get<std::string>()
                << (tex["loaded"].get<bool>() ? "" : "  NOT LOADED") << "\n";
        }
    }
    out << "\nImages (" << j["images"].size() << ")\n";
    for (const auto& i : j["images"]) {
        out << "  [" << i["index"] << "] " << i["name"].get<std::string>()
            << (i["embedded"].get<bool>() ? "  embedded" : "  " + i["path"].get<std::string>());
        if (i["loaded"].get<bool>())
            out << "  " << i["width"] << "x" << i["height"] << "\n";
        else
            out << "  NOT LOADED\n";
    }
    if (!j["cameras"].empty() || !j["lights"].empty()) {
        out << "\nCameras (" << j["cameras"].size() << "), lights (" << j["lights"].size() << ")\n";
        for (const auto& c : j["cameras"])
            out << "  camera " << c["name"].get<std::string>() << "  " << c["type"].get<std::string>() << "\n";
        for (const auto& l : j["lights"])
            out << "  light " << l["name"].get<std::string>() << "  " << l["type"].get<std::string>() << "  colour "
                << vtext(l["color"]) << "  intensity " << num(l["intensity"]) << "  radius " << num(l["radius"])
                << (l["type"] == "spot" ? "  cone " + num(l["inner_cone"]) + " .. " + num(l["outer_cone"]) + " rad"
                                        : std::string())
                << "\n";
    }
    if (!j["skins"].empty() || !j["animations"].empty()) {
        out << "\nSkins (" << j["skins"].size() << "), animations (" << j["animations"].size()
            << "; render --animation N|NAME --time T)\n";
        for (const auto& s : j["skins"])
            out << "  skin " << s["name"].get<std::string>() << "  " << s["joints"] << " joints\n";
        std::size_t index = 0;
        for (const auto& a : j["animations"])
            out << "  [" << index++ << "] " << a["name"].get<std::string>() << "  " << num(a["duration"]) << " s  "
                << a["channels"] << " channels\n";
    }
    out << "\nWarnings (" << j["warnings"].size() << ")\n";
    for (const auto& w : j["warnings"]) out << "  " << w["text"].get<std::string>() << "\n";
}

}  // namespace

void print_gltf_info(const std::string& path, bool as_json, std::ostream& out) {
    const GltfModel model = load_gltf(path);
    Diagnostics flatten_warnings;
    const GltfFlattened flat = flatten_nodes(model, flatten_warnings);
    const json j = to_json(model, flat, flatten_warnings);
    if (as_json)
        out << j.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
    else
        print_table(j, out);
}

}  // namespace lucerna
