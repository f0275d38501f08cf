#include "assets/obj_mesh_builder.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "assets/mikktspace.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// What makes two face corners the same vertex. Corners whose normal is computed also need the same smoothing group
// (smooth normals) or the same face normal (flat normals), or faces that must not share a normal would share one.
struct CornerKey {
    int uv = -1;
    int normal = -1;
    std::uint32_t group = 0;
    glm::vec3 flat{0.0f};
    bool operator==(const CornerKey& o) const {
        return uv == o.uv && normal == o.normal && group == o.group && flat == o.flat;
    }
};

enum : std::uint8_t { kNormalDone = 0, kNormalSmooth = 1 };

class Builder {
public:
    Builder(const tinyobj::attrib_t& attrib, const ObjScan& scan, std::size_t material_count, const std::string& name,
            MeshData& mesh)
        : attrib_(attrib),
          scan_(scan),
          material_count_(material_count),
          name_(name),
          mesh_(mesh),
          positions_(attrib.vertices.size() / 3),
          texcoords_(attrib.texcoords.size() / 2),
          normals_(attrib.normals.size() / 3),
          head_(positions_, kNone) {}

    // Pass 1: triangles per material, in order of first use; checks every index.
    void count(const tinyobj::mesh_t& m) {
        std::size_t corner = 0;
        for (std::size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            const std::size_t n = m.num_face_vertices[f];
            if (corner + n > m.indices.size()) throw Error(name_, 0, "internal: face list shorter than declared");
            for (std::size_t k = 0; k < n; ++k) check(m.indices[corner + k]);
            if (n >= 3) {
                const std::size_t slot = slot_of(m, f);
                if (slot_set_.size() <= slot) slot_set_.resize(slot + 1, kNone);
                if (slot_set_[slot] == kNone) {
                    slot_set_[slot] = std::uint32_t(set_slot_.size());
                    set_slot_.push_back(slot);
                    set_count_.push_back(0);
                }
                set_count_[slot_set_[slot]] += n - 2;
                triangles_ += n - 2;
            }
            corner += n;
        }
    }

    void allocate() {
        if (triangles_ == 0) throw Error(name_, 0, "no triangles left after triangulation");
        if (triangles_ > std::numeric_limits<std::uint32_t>::max() / 3)
            throw Error(name_, 0, "too many triangles for 32-bit indices");
        mesh_.indices.assign(triangles_ * 3, 0);
        cursor_.resize(set_count_.size());
        std::size_t first = 0;
        for (std::size_t s = 0; s < set_count_.size(); ++s) {
            cursor_[s] = first;
            // Slot 0 holds faces without a (known) material: they get the default material, appended last.
            const auto material = set_slot_[s] == 0 ? std::uint32_t(material_count_) : std::uint32_t(set_slot_[s] - 1);
            mesh_.sets.push_back({std::uint32_t(first * 3), std::uint32_t(set_count_[s] * 3), material});
            first += set_count_[s];
        }
        mesh_.vertices.reserve(positions_ + positions_ / 4);
    }

    // Pass 2: vertices (deduplicated) and indices, each triangle written into its material's range.
    void fill(const tinyobj::mesh_t& m) {
        std::size_t corner = 0;
        for (std::size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            const std::size_t n = m.num_face_vertices[f];
            if (n >= 3) {
                const std::uint32_t group = f < m.smoothing_group_ids.size() ? m.smoothing_group_ids[f] : 0;
                const std::size_t set = slot_set_[slot_of(m, f)];
                // tinyobjloader already triangulated; a fan covers anything it left as a polygon.
                for (std::size_t k = 1; k + 1 < n; ++k) {
                    const tinyobj::index_t tri[3] = {m.indices[corner], m.indices[corner + k],
                                                     m.indices[corner + k + 1]};
                    const std::size_t dst = 3 * cursor_[set]++;
                    triangle(tri, group, &mesh_.indices[dst]);
                }
            }
            corner += n;
        }
    }

    void finish() {
        const std::size_t corners = triangles_ * 3;
        mesh_.has_uvs = corners_with_uv_ > 0;
        mesh_.has_normals = corners_with_normal_ == corners;
        if (mesh_.has_uvs && corners_with_uv_ < corners)
            mesh_.diagnostics.warn(name_, 0,
                                   std::to_string(corners - corners_with_uv_) + " of " + std::to_string(corners) +
                                       " face corners have no texture coordinates (they get uv 0 0)");
        if (corners_with_normal_ > 0 && corners_with_normal_ < corners)
            mesh_.diagnostics.warn(name_, 0,
                                   std::to_string(corners - corners_with_normal_) + " of " + std::to_string(corners) +
                                       " face corners have no normal (computed)");
        if (zero_normals_ > 0)
            mesh_.diagnostics.warn(name_, 0, std::to_string(zero_normals_) + " zero-length vn normals replaced by +Z");
        if (triangles_ < scan_.expected_triangles)
            mesh_.diagnostics.warn(name_, 0,
                                   std::to_string(scan_.expected_triangles - triangles_) +
                                       " triangles lost triangulating polygons (degenerate or self-intersecting "
                                       "faces)");
        bool smooth = false;
        for (std::uint8_t f : normal_state_) smooth |= f == kNormalSmooth;
        if (smooth) compute_normals(mesh_, normal_state_);
    }

    bool uses_default_material() const { return !slot_set_.empty() && slot_set_[0] != kNone; }

private:
    std::size_t slot_of(const tinyobj::mesh_t& m, std::size_t face) const {
        const int id = face < m.material_ids.size() ? m.material_ids[face] : -1;
        return id >= 0 && std::size_t(id) < material_count_ ? std::size_t(id) + 1 : 0;
    }

    void check(const tinyobj::index_t& i) const {
        const bool bad = i.vertex_index < 0 || std::size_t(i.vertex_index) >= positions_ || i.texcoord_index < -1 ||
                         (i.texcoord_index >= 0 && std::size_t(i.texcoord_index) >= texcoords_) ||
                         i.normal_index < -1 || (i.normal_index >= 0 && std::size_t(i.normal_index) >= normals_);
        if (bad) throw Error(name_, 0, "face index out of range");
    }

    glm::vec3 position(int v) const {
        const float* p = &attrib_.vertices[3 * std::size_t(v)];
        return {p[0], p[1], p[2]};
    }

    static bool usable(const glm::vec3& v) {
        const float len2 = glm::dot(v, v);
        return std::isfinite(len2) && len2 > 1e-30f;
    }

    void triangle(const tinyobj::index_t (&tri)[3], std::uint32_t group, std::uint32_t* out) {
        // Files without any `s` statement are smoothed as one group (a file with no normals is meant to look
        // smooth); in files that use smoothing groups, `s off` / `s 0` faces are flat.
        const bool flat = scan_.smoothing_statements && group == 0;
        glm::vec3 face_normal(0.0f);
        if (flat && (tri[0].normal_index < 0 || tri[1].normal_index < 0 || tri[2].normal_index < 0)) {
            const glm::vec3 p0 = position(tri[0].vertex_index);
            const glm::vec3 c = glm::cross(position(tri[1].vertex_index) - p0, position(tri[2].vertex_index) - p0);
            face_normal = usable(c) ? glm::normalize(c) : glm::vec3(0.0f, 0.0f, 1.0f);
        }
        for (int k = 0; k < 3; ++k) out[k] = vertex(tri[k], flat, group, face_normal);
    }

    std::uint32_t vertex(const tinyobj::index_t& i, bool flat, std::uint32_t group, const glm::vec3& face_normal) {
        CornerKey key;
        key.uv = i.texcoord_index;
        key.normal = i.normal_index;
        if (i.normal_index < 0) {
            if (flat)
                key.flat = face_normal;
            else
                key.group = group;
        }
        if (i.texcoord_index >= 0) ++corners_with_uv_;
        if (i.normal_index >= 0) ++corners_with_normal_;

        // Candidates share the position index: walk that position's chain.
        std::uint32_t& head = head_[std::size_t(i.vertex_index)];
        for (std::uint32_t v = head; v != kNone; v = next_[v])
            if (keys_[v] == key) return v;

        if (mesh_.vertices.size() >= kNone) throw Error(name_, 0, "too many vertices for 32-bit indices");
        const auto index = std::uint32_t(mesh_.vertices.size());
        Vertex vert;
        vert.position = position(i.vertex_index);
        if (i.texcoord_index >= 0) {
            const float* t = &attrib_.texcoords[2 * std::size_t(i.texcoord_index)];
            vert.uv = {t[0], t[1]};
        }
        std::uint8_t state = kNormalDone;
        if (i.normal_index >= 0) {
            const float* n = &attrib_.normals[3 * std::size_t(i.normal_index)];
            const glm::vec3 nrm(n[0], n[1], n[2]);
            if (usable(nrm)) {
                vert.normal = glm::normalize(nrm);
            } else {
                vert.normal = {0.0f, 0.0f, 1.0f};
                ++zero_normals_;
            }
        } else if (flat) {
            vert.normal = face_normal;
        } else {
            state = kNormalSmooth;
        }
        mesh_.vertices.push_back(vert);
        normal_state_.push_back(state);
        keys_.push_back(key);
        next_.push_back(head);
        head = index;
        return index;
    }

    const tinyobj::attrib_t& attrib_;
    const ObjScan& scan_;
    const std::size_t material_count_;
    const std::string& name_;
    MeshData& mesh_;
    const std::size_t positions_, texcoords_, normals_;

    std::vector<std::size_t> slot_set_;   // material slot (id + 1, 0 = none) -> set index
    std::vector<std::size_t> set_slot_;   // set index -> material slot
    std::vector<std::size_t> set_count_;  // triangles per set
    std::vector<std::size_t> cursor_;     // next triangle to write per set
    std::size_t triangles_ = 0;

    std::vector<std::uint32_t> head_;  // per position index: latest vertex using it
    std::vector<std::uint32_t> next_;  // per vertex: previous vertex with the same position index
    std::vector<CornerKey> keys_;
    std::vector<std::uint8_t> normal_state_;
    std::size_t corners_with_uv_ = 0, corners_with_normal_ = 0, zero_normals_ = 0;
};

}  // namespace

void build_mesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                std::vector<Material> materials, const ObjScan& scan, const ObjLoadOptions& options,
                const std::string& name, MeshData& mesh) {
    Builder builder(attrib, scan, materials.size(), name, mesh);
    for (const auto& s : shapes) builder.count(s.mesh);
    builder.allocate();
    for (const auto& s : shapes) builder.fill(s.mesh);
    builder.finish();

    mesh.materials = std::move(materials);
    if (builder.uses_default_material()) {
        Material fallback;
        bool taken = false;
        for (const auto& m : mesh.materials) taken |= m.name == fallback.name;
        if (taken) fallback.name = "(default)";
        mesh.materials.push_back(std::move(fallback));
    }
    if (options.compute_tangents) {
        if (options.tangent_method == VertexTangents::MikkTSpace)
            compute_mikktspace_tangents(mesh);
        else
            compute_tangents(mesh);
    }
    compute_bounds(mesh);
}

}  // namespace lucerna
