#include "support/obj_oracle.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace lucerna::test {

namespace {

// Our warnings that mark a deliberate difference: the input is not compared.
constexpr const char* kDifferentOnPurpose[] = {
    "is not a valid (finite) number",
    "numbers, got",
    "number, got",
    "face dropped",
    "is out of range",
    "points before the first",
    "malformed vertex reference",
    "decoded from UTF-16",
    "statement ignored",
    "clamped",
    "newmtl without a name",
    "is not a smoothing group",
    "'t' is not supported",
    "'vw' is not supported",
    "is defined again",
    "unknown statement 'usemtl"};  // "usemtlX name": tinyobjloader matches the keyword as a prefix

struct Corner {
    glm::vec3 position{0.0f};
    glm::vec2 uv{0.0f};
    bool has_normal = false;
    glm::vec3 normal{0.0f};
};

bool near(float a, float b) {
    return std::fabs(a - b) <= 1e-5f * std::max(1.0f, std::max(std::fabs(a), std::fabs(b)));
}
bool near(const glm::vec3& a, const glm::vec3& b) {
    return near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z);
}
bool near(const glm::vec2& a, const glm::vec2& b) {
    return near(a.x, b.x) && near(a.y, b.y);
}

bool same_corner(const Corner& oracle, const Vertex& v) {
    if (!near(oracle.position, v.position) || !near(oracle.uv, v.uv)) return false;
    return !oracle.has_normal || glm::dot(oracle.normal, v.normal) > 0.9999f;
}

std::string text(const glm::vec3& v) {
    std::ostringstream s;
    s << "(" << v.x << " " << v.y << " " << v.z << ")";
    return s.str();
}

// A decimal exponent beyond double's range (e400, e-500000) on a number that is still exact: 0e500000 is 0, which we
// read without a warning, while tinyobjloader multiplies by pow(10, exponent) and gets nan (0 * inf) or inf.
bool has_huge_exponent(const std::string& obj) {
    for (std::size_t i = 1; i + 1 < obj.size(); ++i) {
        if ((obj[i] != 'e' && obj[i] != 'E') || !std::isdigit(static_cast<unsigned char>(obj[i - 1]))) continue;
        std::size_t j = i + 1;
        if (obj[j] == '+' || obj[j] == '-') ++j;
        long exponent = 0;
        for (; j < obj.size() && std::isdigit(static_cast<unsigned char>(obj[j])) && exponent < 100000; ++j)
            exponent = exponent * 10 + (obj[j] - '0');
        if (exponent > 300) return true;
    }
    return false;
}

// "usemtlX name" or "mtllibX": unknown statements to us, usemtl / mtllib to tinyobjloader, which matches the keyword
// as a prefix. Looked for in the text: our warnings name only the first few unknown keywords (found by
// fuzz_obj_differential, "usemtl2 white" behind the summary line of unknown statements).
bool has_glued_keyword(const std::string& obj) {
    for (const char* keyword : {"usemtl", "mtllib"})
        for (std::size_t at = obj.find(keyword); at != std::string::npos; at = obj.find(keyword, at + 1)) {
            std::size_t start = at;
            while (start > 0 && (obj[start - 1] == ' ' || obj[start - 1] == '\t')) --start;
            const bool line_start = start == 0 || obj[start - 1] == '\n' || obj[start - 1] == '\r';
            const char next = at + 6 < obj.size() ? obj[at + 6] : '\n';
            if (line_start && !std::isspace(static_cast<unsigned char>(next))) return true;
        }
    return false;
}

// Why the input is not compared ("" when it is).
std::string skip_reason(const std::string& obj, const MeshData& ours, const std::filesystem::path& base_dir) {
    for (const Diagnostic& d : ours.diagnostics.items())
        for (const char* k : kDifferentOnPurpose)
            if (d.message.find(k) != std::string::npos) return "our warning: " + d.message;
    if (obj.find('\0') != std::string::npos) return "NUL bytes";
    if (has_huge_exponent(obj)) return "exponent beyond double's range";
    if (has_glued_keyword(obj)) return "keyword glued to more text (usemtlX, mtllibX)";
    if (obj.find("\\\n") != std::string::npos || obj.find("\\\r") != std::string::npos) return "line continuation";
    // Any usemtl before the last mtllib may name a material that only a later mtllib defines (found by
    // fuzz_obj_differential: a first mtllib naming no file, usemtl, then the mtllib that defines the material).
    const auto usemtl = obj.find("usemtl"), last_mtllib = obj.rfind("mtllib");
    if (usemtl != std::string::npos && (last_mtllib == std::string::npos || last_mtllib > usemtl))
        return "usemtl before mtllib";
    // mtllib names with spaces or escapes, and several names on one line beyond what tinyobjloader splits alike.
    for (std::size_t at = obj.find("mtllib"); at != std::string::npos; at = obj.find("mtllib", at + 6)) {
        const auto end = obj.find_first_of("\r\n", at);
        const std::string line = obj.substr(at, end == std::string::npos ? std::string::npos : end - at);
        if (line.find('\\') != std::string::npos) return "mtllib with backslashes";
        // "mtllib /a.mtl": we open the absolute path, tinyobjloader appends it to the OBJ's folder (found by
        // fuzz_obj_differential).
        const auto name = line.find_first_not_of(" \t", 6);
        if (name != std::string::npos && line[name] == '/') return "absolute mtllib path";
        // "mtllib a b": we read every library named, tinyobjloader only the first file that opens: they differ when
        // two of the names are files (found by fuzz_obj_differential: "mtllib x cornell_box.obj cornell_box.mtl",
        // where it stopped at the .obj).
        int files = 0;
        std::istringstream names(line.substr(6));
        for (std::string n; names >> n;) {
            std::error_code ec;
            files += std::filesystem::is_regular_file(base_dir / n, ec) ? 1 : 0;
        }
        if (files >= 2) return "mtllib naming several files";
    }
    return "";
}

struct OracleFace {
    std::vector<Corner> corners;
    std::string material;
};

void compare_materials(const std::vector<tinyobj::material_t>& theirs, const MeshData& ours,
                       std::vector<std::string>& out) {
    tinyobj::material_t defaults{};  // what tinyobjloader's InitMaterial sets
    defaults.shininess = 1.0f;
    defaults.ior = 1.0f;
    defaults.dissolve = 1.0f;
    const Material our_defaults{};
    for (const MaterialSet& set : ours.sets) {
        const Material& m = ours.materials[set.material];
        if (m.file.empty()) continue;  // our default material
        const auto it = std::find_if(theirs.begin(), theirs.end(), [&](auto& t) { return t.name == m.name; });
        if (it == theirs.end()) {
            out.push_back("material '" + m.name + "' unknown to tinyobjloader");
            continue;
        }
        auto check = [&](const char* what, float t, float t_default, float o, float o_default) {
            if ((t != t_default || o != o_default) && !near(t, o))
                out.push_back("material '" + m.name + "' " + what + ": tinyobjloader " + std::to_string(t) + ", ours " +
                              std::to_string(o));
        };
        for (int c = 0; c < 3; ++c) {
            check("Ka", it->ambient[c], defaults.ambient[c], m.ambient[c], our_defaults.ambient[c]);
            check("Kd", it->diffuse[c], defaults.diffuse[c], m.diffuse[c], our_defaults.diffuse[c]);
            check("Ks", it->specular[c], defaults.specular[c], m.specular[c], our_defaults.specular[c]);
        }
        check("Ns", it->shininess, defaults.shininess, m.shininess, our_defaults.shininess);
        check("Ni", it->ior, defaults.ior, m.ior, our_defaults.ior);
        check("d", it->dissolve, defaults.dissolve, m.opacity, our_defaults.opacity);
        check("illum", float(it->illum), float(defaults.illum), float(m.illum), float(our_defaults.illum));
        const std::string ours_kd = m.diffuse_map ? m.diffuse_map->name : "";
        std::string theirs_kd = it->diffuse_texname;
        std::replace(theirs_kd.begin(), theirs_kd.end(), '\\', '/');
        // tinyobjloader 2.0rc10 leaves the name empty after options it does not know (-colorspace).
        if (ours_kd.find(' ') == std::string::npos && theirs_kd.find(' ') == std::string::npos && !theirs_kd.empty() &&
            ours_kd != theirs_kd)
            out.push_back("material '" + m.name + "' map_Kd: tinyobjloader '" + theirs_kd + "', ours '" + ours_kd +
                          "'");
    }
}

}  // namespace

OracleComparison compare_with_tinyobj(const std::string& obj_text, const std::filesystem::path& base_dir,
                                      const MeshData& ours) {
    OracleComparison r;
    r.skipped = skip_reason(obj_text, ours, base_dir);
    if (!r.skipped.empty()) return r;

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream in(obj_text);
    tinyobj::MaterialFileReader reader(base_dir.string() + "/");
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader, /*triangulate=*/false, false)) {
        r.skipped = "tinyobjloader refused it: " + err.substr(0, 200);
        return r;
    }
    // "newmtl  aaa" (more than one blank before the name): tinyobjloader 2.0rc10 keeps the extra blanks in the name, so
    // "usemtl aaa" finds nothing there; we read the name as "aaa" (found by fuzz_obj_differential after 498k
    // executions, with the issue-356 fixture's MTL).
    for (const tinyobj::material_t& m : materials)
        if (!m.name.empty() && (m.name[0] == ' ' || m.name[0] == '\t')) {
            r.skipped = "newmtl with more than one blank before the name";
            return r;
        }
    r.compared = true;

    // The oracle's faces in file order (shapes are consecutive runs of the file).
    std::vector<OracleFace> faces;
    for (const tinyobj::shape_t& s : shapes) {
        std::size_t k = 0;
        for (std::size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
            const std::size_t n = s.mesh.num_face_vertices[f];
            OracleFace face;
            const int id = f < s.mesh.material_ids.size() ? s.mesh.material_ids[f] : -1;
            face.material = id >= 0 && std::size_t(id) < materials.size() ? materials[std::size_t(id)].name : "";
            for (std::size_t c = 0; c < n; ++c, ++k) {
                const tinyobj::index_t& i = s.mesh.indices[k];
                Corner corner;
                corner.position = {attrib.vertices[3 * std::size_t(i.vertex_index)],
                                   attrib.vertices[3 * std::size_t(i.vertex_index) + 1],
                                   attrib.vertices[3 * std::size_t(i.vertex_index) + 2]};
                if (i.texcoord_index >= 0)
                    corner.uv = {attrib.texcoords[2 * std::size_t(i.texcoord_index)],
                                 attrib.texcoords[2 * std::size_t(i.texcoord_index) + 1]};
                if (i.normal_index >= 0) {
                    const glm::vec3 nrm(attrib.normals[3 * std::size_t(i.normal_index)],
                                        attrib.normals[3 * std::size_t(i.normal_index) + 1],
                                        attrib.normals[3 * std::size_t(i.normal_index) + 2]);
                    const float len = glm::length(nrm);
                    corner.has_normal = std::isfinite(len) && len > 1e-15f;
                    if (corner.has_normal) corner.normal = nrm / len;
                }
                face.corners.push_back(corner);
            }
            if (n >= 3) faces.push_back(std::move(face));
        }
    }

    // Our sets by material name ("" = our default material), each with a cursor.
    std::map<std::string, std::pair<std::size_t, std::size_t>> cursor;  // name -> (next index, end)
    for (const MaterialSet& set : ours.sets) {
        const Material& m = ours.materials[set.material];
        const std::string name = m.file.empty() ? "" : m.name;
        if (cursor.count(name)) r.mismatches.push_back("two sets for material '" + name + "'");
        cursor[name] = {set.first_index, set.first_index + set.index_count};
    }
    std::size_t expected = 0;
    for (const OracleFace& face : faces) {
        const std::size_t n = face.corners.size();
        expected += n - 2;
        auto it = cursor.find(face.material);
        if (it == cursor.end() || it->second.first + 3 * (n - 2) > it->second.second) {
            r.mismatches.push_back("no triangles left in our set of material '" + face.material + "'");
            break;
        }
        const std::size_t first = it->second.first;
        it->second.first += 3 * (n - 2);
        ++r.faces;
        for (std::size_t k = 0; k < 3 * (n - 2); ++k) {
            const Vertex& v = ours.vertices[ours.indices[first + k]];
            // A triangle is the face itself, corner by corner; a polygon's triangles use only its corners.
            bool found = n == 3 && same_corner(face.corners[k], v);
            for (std::size_t c = 0; c < n && n > 3 && !found; ++c) found = same_corner(face.corners[c], v);
            if (!found) {
                r.mismatches.push_back("face " + std::to_string(r.faces - 1) + " (material '" + face.material +
                                       "'): our corner " + std::to_string(k) + " " + text(v.position) +
                                       (n == 3 ? " differs" : " is not one of its corners"));
                break;
            }
        }
        if (r.mismatches.size() > 10) break;
    }
    if (r.mismatches.empty() && expected != ours.triangle_count())
        r.mismatches.push_back("tinyobjloader's faces make " + std::to_string(expected) + " triangles, ours " +
                               std::to_string(ours.triangle_count()));
    compare_materials(materials, ours, r.mismatches);
    return r;
}

}  // namespace lucerna::test
