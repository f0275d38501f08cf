#include "app/info_command.hpp"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/gltf_info.hpp"
#include "assets/gltf_loader.hpp"
#include "assets/image_io.hpp"
#include "assets/obj_loader.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

struct MapSlot {
    const char* keyword;
    const std::optional<TextureMap> Material::*map;
};
constexpr MapSlot kSlots[] = {{"map_Kd", &Material::diffuse_map},
                              {"map_Bump", &Material::normal_map},
                              {"map_Ks", &Material::specular_map},
                              {"map_d", &Material::alpha_map},
                              {"map_Ka", &Material::ambient_map}};

struct TextureStatus {
    bool loaded = false;
    int width = 0, height = 0;
    BumpKind kind = BumpKind::Unknown;
};

const char* kind_name(BumpKind k) {
    switch (k) {
        case BumpKind::NormalMap:
            return "normal map";
        case BumpKind::HeightMap:
            return "height map";
        case BumpKind::Unknown:
            break;
    }
    return "unknown";
}

// Everything the report shows, gathered once for both output formats.
struct Report {
    MeshData mesh;
    MtlColors mtl_colors = MtlColors::Linear;
    std::map<std::string, TextureStatus> textures;  // by resolved path
};

Report gather(const std::string& path, const ObjLoadOptions& options) {
    Report r{load_obj(path, options), options.mtl_colors, {}};
    Diagnostics texture_warnings;
    for (Material& m : r.mesh.materials) {
        for (const MapSlot& slot : kSlots) {
            const auto& map = m.*slot.map;
            if (!map) continue;
            auto [it, fresh] = r.textures.try_emplace(map->path);
            if (fresh) {
                Diagnostics why;
                if (auto image = load_image(map->path, why)) {
                    it->second = {true, image->width, image->height, classify_bump_image(*image)};
                }
                // Point at the MTL statement that names the texture: that is the line to fix.
                for (const auto& d : why.items())
                    texture_warnings.warn(m.file.empty() ? d.file : m.file, map->line,
                                          std::string(slot.keyword) + " of material '" + m.name + "': " + d.message +
                                              " (" + map->path + ")");
            }
            if (&map == &m.normal_map && it->second.loaded) m.bump_kind = it->second.kind;
        }
    }
    r.mesh.diagnostics.append(texture_warnings);
    return r;
}

std::string fmt(const char* format, double a) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, a);
    return buf;
}

std::string vec3_text(const glm::vec3& v) {
    return fmt("%.3f", v.x) + " " + fmt("%.3f", v.y) + " " + fmt("%.3f", v.z);
}

std::string options_text(const TextureMap& t) {
    std::string s;
    if (t.scale != glm::vec2(1.0f)) s += " -s " + fmt("%g", t.scale.x) + " " + fmt("%g", t.scale.y);
    if (t.offset != glm::vec2(0.0f)) s += " -o " + fmt("%g", t.offset.x) + " " + fmt("%g", t.offset.y);
    if (t.bump_multiplier != 1.0f) s += " -bm " + fmt("%g", t.bump_multiplier);
    if (t.clamp) s += " -clamp on";
    if (!t.imfchan.empty()) s += " -imfchan " + t.imfchan;
    return s;
}

nlohmann::json vec_json(const glm::vec2& v) {
    return {v.x, v.y};
}
nlohmann::json vec_json(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

nlohmann::json to_json(const Report& r) {
    const MeshData& mesh = r.mesh;
    nlohmann::json j;
    j["file"] = mesh.source;
    j["vertices"] = mesh.vertices.size();
    j["triangles"] = mesh.triangle_count();
    j["has_uvs"] = mesh.has_uvs;
    j["has_normals"] = mesh.has_normals;
    j["has_tangents"] = mesh.has_tangents;
    j["mtl_colors"] = to_string(r.mtl_colors);
    j["bounds"] = {{"min", vec_json(mesh.bounds.min)},
                   {"max", vec_json(mesh.bounds.max)},
                   {"center", vec_json(mesh.bounds.center())},
                   {"size", vec_json(mesh.bounds.size())},
                   {"radius", mesh.bounds.radius()}};
    j["materials"] = nlohmann::json::array();
    for (std::size_t i = 0; i < mesh.materials.size(); ++i) {
        const Material& m = mesh.materials[i];
        nlohmann::json mj = {{"index", i},
                             {"name", m.name},
                             {"file", m.file},
                             {"line", m.line},
                             {"ambient", vec_json(m.ambient)},
                             {"diffuse", vec_json(m.diffuse)},
                             {"specular", vec_json(m.specular)},
                             {"emission", vec_json(m.emission)},
                             {"shininess", m.shininess},
                             {"ior", m.ior},
                             {"opacity", m.opacity},
                             {"illum", m.illum},
                             {"uv_scale", vec_json(m.uv_scale)},
                             {"uv_offset", vec_json(m.uv_offset)},
                             {"normal_factor", m.normal_factor},
                             {"bump_kind", kind_name(m.bump_kind)}};
        mj["maps"] = nlohmann::json::object();
        for (const MapSlot& slot : kSlots) {
            const auto& map = m.*slot.map;
            if (!map) continue;
            const TextureStatus& st = r.textures.at(map->path);
            nlohmann::json t = {{"name", map->name},
                                {"path", map->path},
                                {"line", map->line},
                                {"scale", vec_json(map->scale)},
                                {"offset", vec_json(map->offset)},
                                {"bump_multiplier", map->bump_multiplier},
                                {"clamp", map->clamp},
                                {"imfchan", map->imfchan},
                                {"loaded", st.loaded}};
            if (st.loaded) {
                t["width"] = st.width;
                t["height"] = st.height;
            }
            if (&map == &m.normal_map) t["kind"] = st.loaded ? kind_name(st.kind) : "unknown";
            mj["maps"][slot.keyword] = t;
        }
        j["materials"].push_back(mj);
    }
    j["material_sets"] = nlohmann::json::array();
    for (std::size_t i = 0; i < mesh.sets.size(); ++i) {
        const MaterialSet& s = mesh.sets[i];
        j["material_sets"].push_back(
            {{"index", i},
             {"material", s.material},
             {"material_name", s.material < mesh.materials.size() ? mesh.materials[s.material].name : std::string()},
             {"first_index", s.first_index},
             {"index_count", s.index_count},
             {"first_triangle", s.first_triangle()},
             {"triangle_count", s.triangle_count()},
             {"upper_limit", s.upper_limit()}});
    }
    j["warnings"] = nlohmann::json::array();
    for (const auto& d : mesh.diagnostics.items())
        j["warnings"].push_back({{"file", d.file},
                                 {"line", d.line},
                                 {"message", d.message},
                                 {"severity", d.severity == Severity::Info ? "info" : "warning"},
                                 {"text", d.text()}});
    return j;
}

void print_table(const Report& r, std::ostream& out) {
    const MeshData& mesh = r.mesh;
    out << mesh.source << "\n"
        << "  vertices " << mesh.vertices.size() << ", triangles " << mesh.triangle_count() << ", uvs "
        << (mesh.has_uvs ? "yes" : "no") << ", normals " << (mesh.has_normals ? "from file" : "computed")
        << ", tangents " << (mesh.has_tangents ? "computed" : "no") << "\n"
        << "  bounds min " << vec3_text(mesh.bounds.min) << "  max " << vec3_text(mesh.bounds.max) << "  size "
        << vec3_text(mesh.bounds.size()) << "\n"
        << "  MTL colours (Ka Kd Ks) read as " << (r.mtl_colors == MtlColors::Srgb ? "sRGB" : "linear")
        << " (--mtl-colors)\n\n";

    out << "Materials (" << mesh.materials.size() << ")\n";
    for (std::size_t i = 0; i < mesh.materials.size(); ++i) {
        const Material& m = mesh.materials[i];
        out << "  [" << i << "] " << m.name;
        if (!m.file.empty()) out << "  (" << m.file << ":" << m.line << ")";
        out << "\n      Ka " << vec3_text(m.ambient) << "  Kd " << vec3_text(m.diffuse) << "  Ks "
            << vec3_text(m.specular) << "\n      Ns " << fmt("%g", m.shininess) << "  d " << fmt("%g", m.opacity)
            << "  illum " << m.illum << "  uv scale " << fmt("%g", m.uv_scale.x) << " " << fmt("%g", m.uv_scale.y)
            << "  normal factor " << fmt("%g", m.normal_factor) << "\n";
        for (const MapSlot& slot : kSlots) {
            const auto& map = m.*slot.map;
            if (!map) continue;
            const TextureStatus& st = r.textures.at(map->path);
            out << "      " << slot.keyword << " " << map->name << options_text(*map) << "\n        -> " << map->path
                << "  ";
            if (st.loaded)
                out << "loaded " << st.width << "x" << st.height;
            else
                out << "NOT LOADED";
            if (&map == &m.normal_map && st.loaded) out << ", " << kind_name(st.kind);
            out << "\n";
        }
    }

    // The lecture's view: first triangle, triangle count and upper limit (material_sets[i]) of each set.
    out << "\nMaterial sets (" << mesh.sets.size() << ")\n  set  first      count      upper      material\n";
    for (std::size_t i = 0; i < mesh.sets.size(); ++i) {
        const MaterialSet& s = mesh.sets[i];
        char buf[128];
        std::snprintf(buf, sizeof buf, "  %-4zu %-10u %-10u %-10u ", i, s.first_triangle(), s.triangle_count(),
                      s.upper_limit());
        out << buf << (s.material < mesh.materials.size() ? mesh.materials[s.material].name : "?") << "\n";
    }

    out << "\nWarnings (" << mesh.diagnostics.size() << ")\n";
    for (const auto& d : mesh.diagnostics.items()) out << "  " << d.text() << "\n";
}

}  // namespace

int run_info(const std::string& path, bool json, std::ostream& out, std::ostream& err, const ObjLoadOptions& options) {
    try {
        if (is_gltf_path(path)) {
            print_gltf_info(path, json, out);
            return 0;
        }
        const Report report = gather(path, options);
        if (json) {
            // Names come from user files: replace invalid UTF-8 rather than throwing.
            out << to_json(report).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        } else {
            print_table(report, out);
        }
        return 0;
    } catch (const Error& e) {
        err << "lucerna: error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        err << "lucerna: error: " << path << ": " << e.what() << "\n";
    }
    return 1;
}

}  // namespace lucerna
