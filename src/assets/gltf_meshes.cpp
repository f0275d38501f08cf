// glTF meshes -> one MeshData each: every primitive appends its vertices and triangles and closes one material set.
// Strips and fans become triangle lists, non-indexed primitives get indices, primitives without normals get flat
// normals (the glTF rule; their tangents are then ignored) and normal-mapped primitives without TANGENT get
// MikkTSpace tangents.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "assets/gltf_accessor.hpp"
#include "assets/gltf_internal.hpp"
#include "assets/mikktspace.hpp"
#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

// Triangle list (indices into the primitive's vertices) from a primitive's index stream.
std::vector<std::uint32_t> triangles(const Context& c, const std::string& where, int mode,
                                     const std::vector<std::uint32_t>& in) {
    std::vector<std::uint32_t> out;
    const std::size_t n = in.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (n % 3) c.warn(where, std::to_string(n % 3) + " indices after the last whole triangle ignored");
        out.assign(in.begin(), in.begin() + std::ptrdiff_t(n - n % 3));
        return out;
    }
    if (n < 3) return out;
    out.reserve((n - 2) * 3);
    for (std::size_t i = 0; i + 2 < n; ++i) {
        std::uint32_t a, b, d;
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // glTF: {v_i, v_i+(1+i%2), v_i+(2-i%2)}
            a = in[i];
            b = in[i + 1 + i % 2];
            d = in[i + 2 - i % 2];
        } else {  // fan: {v_i+1, v_i+2, v_0}
            a = in[i + 1];
            b = in[i + 2];
            d = in[0];
        }
        if (a == b || b == d || a == d) continue;  // strips use repeated indices to restart
        out.insert(out.end(), {a, b, d});
    }
    return out;
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "points";
        case TINYGLTF_MODE_LINE:
            return "lines";
        case TINYGLTF_MODE_LINE_LOOP:
            return "line loop";
        case TINYGLTF_MODE_LINE_STRIP:
            return "line strip";
        default:
            return "unknown mode";
    }
}

const AccessorRequest kPosition{"POSITION", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
const AccessorRequest kNormal{"NORMAL", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
const AccessorRequest kTangent{"TANGENT", {TINYGLTF_TYPE_VEC4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
const AccessorRequest kTexcoord{
    "TEXCOORD_0",
    {TINYGLTF_TYPE_VEC2},
    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
    true};
// KHR_mesh_quantization (what gltfpack writes by default): integer attributes, the dequantization scale and offset
// in the node transform (positions) or a KHR_texture_transform (texture coordinates). Normals and tangents must be
// normalized signed integers; positions and texture coordinates may be any 8/16-bit integers, normalized or not.
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE, kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT, kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
const AccessorRequest kQuantizedPosition{
    "POSITION", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT, kByte, kUByte, kShort, kUShort}, false};
const AccessorRequest kQuantizedNormal{
    "NORMAL", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT, kByte, kShort}, true};
const AccessorRequest kQuantizedTangent{
    "TANGENT", {TINYGLTF_TYPE_VEC4}, {TINYGLTF_COMPONENT_TYPE_FLOAT, kByte, kShort}, true};
const AccessorRequest kQuantizedTexcoord{
    "TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, {TINYGLTF_COMPONENT_TYPE_FLOAT, kByte, kUByte, kShort, kUShort}, false};
const AccessorRequest kColor{
    "COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, {TINYGLTF_COMPONENT_TYPE_FLOAT, kUByte, kUShort}, true};

bool uses_quantization(const tinygltf::Model& model) {
    return std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_mesh_quantization") !=
               model.extensionsUsed.end() ||
           std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), "KHR_mesh_quantization") !=
               model.extensionsRequired.end();
}

// Reads an optional attribute whose count must match POSITION's; returns false (and warns) when unusable.
bool optional_attribute(const Context& c, const tinygltf::Primitive& p, const char* name, const AccessorRequest& req,
                        const std::string& where, std::size_t count, std::vector<float>& out) {
    auto it = p.attributes.find(name);
    if (it == p.attributes.end()) return false;
    int components = 0;
    const std::string path = where + "/attributes/" + name;
    out = read_floats(c.model, it->second, req, c.file, path, components);
    if (out.size() / std::size_t(components) != count)
        throw Error(c.file, 0,
                    path + ": count " + std::to_string(out.size() / std::size_t(components)) +
                        " differs from POSITION's " + std::to_string(count));
    std::size_t bad = 0;
    for (float v : out) bad += !std::isfinite(v);
    if (bad) {
        c.warn(path, std::to_string(bad) + " non-finite values; the attribute is ignored");
        return false;
    }
    return true;
}

class MeshBuilder {
public:
    MeshBuilder(const Context& c, GltfMesh& mesh, std::set<std::string>& ignored, DeformationBuilder& deformation)
        : c_(c), mesh_(mesh), ignored_(ignored), deformation_(deformation) {}

    void add(const tinygltf::Primitive& p, const std::string& where) {
        GltfPrimitiveInfo info;
        info.mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        info.indexed = p.indices >= 0;
        for (const auto& [name, accessor] : p.attributes) {
            info.attributes.push_back(name);
            if (name != "POSITION" && name != "NORMAL" && name != "TANGENT" && name != "TEXCOORD_0" &&
                name != "TEXCOORD_1" && name != "COLOR_0" && name.rfind("JOINTS_", 0) != 0 &&
                name.rfind("WEIGHTS_", 0) != 0)
                ignored_.insert(name);
        }
        info.material = material_index(p.material, where);
        if (info.mode < TINYGLTF_MODE_POINTS || info.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
            c_.warn(where + "/mode", std::string(mode_name(info.mode)) + " (mode " + std::to_string(info.mode) +
                                         ") is not a glTF primitive mode; primitive skipped");
            mesh_.primitives.push_back(std::move(info));
            return;
        }
        auto pos = p.attributes.find("POSITION");
        if (pos == p.attributes.end()) {
            c_.warn(where + "/attributes", "no POSITION; primitive skipped");
            mesh_.primitives.push_back(std::move(info));
            return;
        }
        const bool quantized = uses_quantization(c_.model);
        int components = 0;
        const std::vector<float> positions =
            read_floats(c_.model, pos->second, quantized ? kQuantizedPosition : kPosition, c_.file,
                        where + "/attributes/POSITION", components);
        const std::size_t n = positions.size() / 3;
        for (std::size_t i = 0; i < positions.size(); ++i)
            if (!std::isfinite(positions[i]))
                throw Error(c_.file, 0,
                            where + "/attributes/POSITION: vertex " + std::to_string(i / 3) + " is not finite");
        std::vector<float> normals, uvs, tangents;
        info.normals_supplied =
            optional_attribute(c_, p, "NORMAL", quantized ? kQuantizedNormal : kNormal, where, n, normals);
        const bool has_uv =
            optional_attribute(c_, p, "TEXCOORD_0", quantized ? kQuantizedTexcoord : kTexcoord, where, n, uvs);
        info.tangents_supplied =
            info.normals_supplied &&
            optional_attribute(c_, p, "TANGENT", quantized ? kQuantizedTangent : kTangent, where, n, tangents);
        if (!info.normals_supplied && p.attributes.count("TANGENT"))
            c_.warn(where + "/attributes/TANGENT", "ignored: the primitive has no normals (flat normals computed)");

        std::vector<std::uint32_t> stream;
        if (info.indexed) {
            stream = read_indices(c_.model, p.indices, c_.file, where + "/indices");
            for (std::uint32_t index : stream)
                if (index >= n)
                    throw Error(
                        c_.file, 0,
                        where + "/indices: index " + std::to_string(index) + " past vertex count " + std::to_string(n));
        } else {
            stream.resize(n);
            for (std::size_t i = 0; i < n; ++i) stream[i] = std::uint32_t(i);
        }
        if (info.mode <= TINYGLTF_MODE_LINE_STRIP) {
            add_points_or_lines(p, info, where, stream, positions, normals, uvs, has_uv);
            return;
        }
        const std::vector<std::uint32_t> tris = triangles(c_, where, info.mode, stream);
        if (tris.empty()) {
            c_.warn(where, "no triangles; primitive skipped");
            mesh_.primitives.push_back(std::move(info));
            return;
        }

        MeshData& d = mesh_.data;
        auto vertex = [&](std::size_t i) {
            Vertex v;
            v.position = {positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]};
            if (info.normals_supplied) {
                const glm::vec3 nrm(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]);
                v.normal = glm::length(nrm) > 0.0f ? glm::normalize(nrm) : glm::vec3(0, 0, 1);
            }
            if (has_uv) v.uv = {uvs[i * 2], 1.0f - uvs[i * 2 + 1]};  // glTF v runs down; ours up
            if (info.tangents_supplied) {
                const float w = tangents[i * 4 + 3] < 0.0f ? -1.0f : 1.0f;
                v.tangent = {tangents[i * 4], tangents[i * 4 + 1], tangents[i * 4 + 2], w};
            }
            return v;
        };
        const std::size_t first_index = d.indices.size();
        const std::size_t base = d.vertices.size();
        if (d.vertices.size() + (info.normals_supplied ? n : tris.size()) > std::size_t(UINT32_MAX))
            throw Error(c_.file, 0, where + ": too many vertices in one mesh");
        std::vector<std::uint32_t> origin;  // the source vertex of each vertex appended
        if (info.normals_supplied) {
            for (std::size_t i = 0; i < n; ++i) d.vertices.push_back(vertex(i));
            for (std::uint32_t t : tris) d.indices.push_back(std::uint32_t(base + t));
            origin.resize(n);
            for (std::size_t i = 0; i < n; ++i) origin[i] = std::uint32_t(i);
        } else {
            origin = tris;
            // Flat normals: every triangle gets its own three vertices.
            for (std::size_t t = 0; t < tris.size(); t += 3) {
                Vertex a = vertex(tris[t]), b = vertex(tris[t + 1]), e = vertex(tris[t + 2]);
                const glm::vec3 cross = glm::cross(b.position - a.position, e.position - a.position);
                const glm::vec3 nrm = glm::length(cross) > 0.0f ? glm::normalize(cross) : glm::vec3(0, 0, 1);
                a.normal = b.normal = e.normal = nrm;
                for (const Vertex& v : {a, b, e}) {
                    d.indices.push_back(std::uint32_t(d.vertices.size()));
                    d.vertices.push_back(v);
                }
            }
        }
        const Material& material = c_.out.materials[std::size_t(info.material)];
        if (material.has_normal_maps() && !info.tangents_supplied) {
            if (!has_uv)
                c_.warn(where, "material '" + material.name + "' has a normal map but the primitive has no TEXCOORD_0");
            else if (c_.options.generate_tangents) {
                apply_mikktspace_tangents(d.vertices, d.indices, first_index, d.indices.size() - first_index, &origin);
                info.tangents_generated = true;
            }
        }
        deformation_.add(p, where, n, origin);
        add_extras(p, where, n, origin, quantized);
        all_normals_ &= info.normals_supplied;
        any_uvs_ |= has_uv;
        if (material.has_normal_maps()) all_tangents_ &= info.tangents_supplied || info.tangents_generated;
        d.close_set(local_material(info.material));
        info.set = int(d.sets.size()) - 1;
        mesh_.primitives.push_back(std::move(info));
    }

    void finish() {
        MeshData& d = mesh_.data;
        d.has_normals = all_normals_ && !d.vertices.empty();
        d.has_uvs = any_uvs_;
        d.has_tangents = all_tangents_ && !d.vertices.empty();
        compute_bounds(d);
        deformation_.finish(d);
        if (any_color_ || any_uv1_) {
            d.extras = std::move(extras_);
            d.has_colors = any_color_;
            d.has_uv1 = any_uv1_;
        }
    }

private:
    // Points and lines (modes 0-3) keep their vertices as they are; strips and loops become pairs. Without normals
    // they are unlit, as the spec says (their material's base colour, no lighting); with normals, lit as surfaces.
    void add_points_or_lines(const tinygltf::Primitive& p, GltfPrimitiveInfo& info, const std::string& where,
                             const std::vector<std::uint32_t>& stream, const std::vector<float>& positions,
                             const std::vector<float>& normals, const std::vector<float>& uvs, bool has_uv) {
        std::vector<std::uint32_t> elements;
        Primitive primitive = Primitive::Lines;
        if (info.mode == TINYGLTF_MODE_POINTS) {
            primitive = Primitive::Points;
            elements = stream;
        } else if (info.mode == TINYGLTF_MODE_LINE) {
            elements.assign(stream.begin(), stream.begin() + std::ptrdiff_t(stream.size() / 2 * 2));
            if (stream.size() % 2) c_.warn(where, "odd index count for lines; the last index is dropped");
        } else {  // LINE_STRIP, LINE_LOOP: consecutive pairs, the loop closed back to its first vertex
            for (std::size_t i = 0; i + 1 < stream.size(); ++i)
                elements.insert(elements.end(), {stream[i], stream[i + 1]});
            if (info.mode == TINYGLTF_MODE_LINE_LOOP && stream.size() > 2)
                elements.insert(elements.end(), {stream.back(), stream.front()});
        }
        if (elements.empty()) {
            c_.warn(where, std::string("no ") + mode_name(info.mode) + "; primitive skipped");
            mesh_.primitives.push_back(std::move(info));
            return;
        }
        MeshData& d = mesh_.data;
        const std::size_t n = positions.size() / 3;
        if (d.vertices.size() + n > std::size_t(UINT32_MAX))
            throw Error(c_.file, 0, where + ": too many vertices in one mesh");
        const std::size_t base = d.vertices.size();
        for (std::size_t i = 0; i < n; ++i) {
            Vertex v;
            v.position = {positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]};
            if (info.normals_supplied) {
                const glm::vec3 nrm(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]);
                v.normal = glm::length(nrm) > 0.0f ? glm::normalize(nrm) : glm::vec3(0, 0, 1);
            }
            if (has_uv) v.uv = {uvs[i * 2], 1.0f - uvs[i * 2 + 1]};
            d.vertices.push_back(v);
        }
        for (std::uint32_t e : elements) d.indices.push_back(std::uint32_t(base + e));
        std::vector<std::uint32_t> origin(n);
        for (std::size_t i = 0; i < n; ++i) origin[i] = std::uint32_t(i);
        deformation_.add(p, where, n, origin);
        add_extras(p, where, n, origin, uses_quantization(c_.model));
        any_uvs_ |= has_uv;
        all_normals_ &= info.normals_supplied;
        d.close_set(local_material(info.material, !info.normals_supplied), primitive);
        info.set = int(d.sets.size()) - 1;
        mesh_.primitives.push_back(std::move(info));
    }

    // COLOR_0 (RGB or RGBA: float or normalised) and TEXCOORD_1 of the vertices just appended (source vertices
    // `origin`), white and 0 where absent.
    void add_extras(const tinygltf::Primitive& p, const std::string& where, std::size_t count,
                    const std::vector<std::uint32_t>& origin, bool quantized) {
        std::vector<float> colors, uv1;
        int color_components = 0;
        if (auto it = p.attributes.find("COLOR_0"); it != p.attributes.end()) {
            const std::string path = where + "/attributes/COLOR_0";
            colors = read_floats(c_.model, it->second, kColor, c_.file, path, color_components);
            if (colors.size() != count * std::size_t(color_components))
                throw Error(c_.file, 0,
                            path + ": count " + std::to_string(colors.size() / std::size_t(color_components)) +
                                " differs from POSITION's " + std::to_string(count));
            for (float& v : colors) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
        }
        AccessorRequest uv1_request = quantized ? kQuantizedTexcoord : kTexcoord;
        uv1_request.what = "TEXCOORD_1";
        const bool has_uv1 = optional_attribute(c_, p, "TEXCOORD_1", uv1_request, where, count, uv1);
        any_color_ |= !colors.empty();
        any_uv1_ |= has_uv1;
        const std::size_t first = extras_.size();
        extras_.resize(first + origin.size());
        for (std::size_t i = 0; i < origin.size(); ++i) {
            VertexExtra& e = extras_[first + i];
            const std::size_t v = origin[i];
            if (!colors.empty()) {
                const float* c = &colors[v * std::size_t(color_components)];
                e.color = glm::vec4(c[0], c[1], c[2], color_components == 4 ? c[3] : 1.0f);
            }
            if (has_uv1) e.uv1 = {uv1[v * 2], 1.0f - uv1[v * 2 + 1]};  // glTF v runs down; ours up
        }
    }

    int material_index(int index, const std::string& where) {
        if (index >= 0 && std::size_t(index) < c_.model.materials.size()) return index;
        if (index >= 0)
            c_.warn(where + "/material", "material " + std::to_string(index) + " does not exist; default used");
        // glTF's default material: white, metallic 1, roughness 1. Appended once, after the file's materials.
        if (c_.out.materials.size() == c_.model.materials.size()) {
            Material m;
            m.name = "default";
            m.shading = ShadingModel::MetallicRoughness;
            m.diffuse = glm::vec3(1.0f);
            m.file = c_.file;
            c_.out.materials.push_back(m);
        }
        return int(c_.model.materials.size());
    }

    // The mesh's own copy of material `global` (an unlit one for points and lines without normals).
    std::uint32_t local_material(int global, bool unlit = false) {
        const Material& material = c_.out.materials[std::size_t(global)];
        const bool want = unlit || material.unlit;
        for (std::size_t i = 0; i < mesh_.material_indices.size(); ++i)
            if (mesh_.material_indices[i] == global && mesh_.data.materials[i].unlit == want) return std::uint32_t(i);
        mesh_.material_indices.push_back(global);
        mesh_.data.materials.push_back(material);
        mesh_.data.materials.back().unlit = want;
        return std::uint32_t(mesh_.material_indices.size() - 1);
    }

    const Context& c_;
    GltfMesh& mesh_;
    std::set<std::string>& ignored_;
    DeformationBuilder& deformation_;
    std::vector<VertexExtra> extras_;  // one per vertex appended so far
    bool any_color_ = false, any_uv1_ = false;
    bool all_normals_ = true, any_uvs_ = false, all_tangents_ = true;
};

}  // namespace

void read_meshes(const Context& c) {
    std::set<std::string> ignored;
    for (std::size_t m = 0; m < c.model.meshes.size(); ++m) {
        const tinygltf::Mesh& src = c.model.meshes[m];
        const std::string where = "/meshes/" + std::to_string(m);
        GltfMesh mesh;
        mesh.name = src.name.empty() ? "mesh " + std::to_string(m) : src.name;
        mesh.data.source = c.file;
        DeformationBuilder deformation(c, src, where);
        MeshBuilder builder(c, mesh, ignored, deformation);
        for (std::size_t p = 0; p < src.primitives.size(); ++p)
            builder.add(src.primitives[p], where + "/primitives/" + std::to_string(p));
        builder.finish();
        c.out.meshes.push_back(std::move(mesh));
    }
    if (!ignored.empty()) {
        std::string list;
        for (const std::string& s : ignored) list += (list.empty() ? "" : ", ") + s;
        c.warn("/meshes", "vertex attributes not supported, ignored: " + list);
    }
}

}  // namespace lucerna::gltf
