#include "assets/obj_build.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "assets/big_arrays.hpp"
#include "assets/obj_triangulate.hpp"
#include "assets/text_scan.hpp"
#include "core/error.hpp"

namespace lucerna::obj {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::int32_t kDropped = INT32_MIN;  // Face::material of a face with a bad vertex index

constexpr std::uint32_t kFlat = 0xffffffffu;  // CornerKey::group of a corner with a flat (face) normal

// What makes two face corners the same vertex, besides the position index. Corners whose normal is computed also
// need the same smoothing group (smooth normals) or the same face normal (flat normals, which the vertex holds), or
// faces that must not share a normal would share one. While the mesh is built the key lives in the vertex's tangent,
// which is computed afterwards: no table of its own to allocate and fill.
struct CornerKey {
    std::int32_t uv = kNoIndex;
    std::int32_t normal = kNoIndex;
    std::uint32_t group = 0;     // smoothing group (no vn), kFlat (no vn, flat face), 0 (vn given)
    std::uint32_t next = kNone;  // previous vertex with the same position index
};
static_assert(sizeof(CornerKey) == sizeof(glm::vec4));

CornerKey key_of(const Vertex& v) {
    return std::bit_cast<CornerKey>(v.tangent);
}

enum : std::uint8_t { kNormalDone = 0, kNormalSmooth = 1 };

struct Repeated {
    int line = 0;
    std::string message;
    std::size_t count = 0;
    void add(int at, const std::string& text) {
        if (count++ == 0) {
            line = at;
            message = text;
        }
    }
    void emit(const std::string& name, Diagnostics& d) const {
        if (count)
            d.warn(name, line, message + (count > 1 ? " (" + std::to_string(count) + " corners, first one here)" : ""));
    }
};

bool usable(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    return std::isfinite(len2) && len2 > 1e-30f;
}

class Builder {
public:
    Builder(Geometry& g, std::size_t material_count, const std::string& name, MeshData& mesh)
        : g_(g),
          material_count_(material_count),
          name_(name),
          mesh_(mesh),
          positions_(g.positions.size() / 3),
          texcoords_(g.texcoords.size() / 2),
          normals_(g.normals.size() / 3) {
        reserve_huge(head_, positions_);
        head_.assign(positions_, kNone);
    }

    // Pass 1: checks every index, gives each face its material slot, counts triangles per set (first-use order).
    void count(const std::vector<int>& slot_of_usemtl) {
        static const char* kinds[] = {"vertex", "texture coordinate", "normal"};
        static const char* statements[] = {"v", "vt", "vn"};
        static const char* consequence[] = {"; face dropped", "; the corner gets no texture coordinates",
                                            "; its normal is computed"};
        const std::size_t counts[3] = {positions_, texcoords_, normals_};
        // Only the first corner of each kind is reported (with the count): its message is built once.
        auto out_of_range = [&](int kind, std::int32_t value, int line) {
            Repeated& r = bad_[kind];
            if (r.count++ > 0) return;
            r.line = line;
            r.message = std::string("f: ") + kinds[kind] + " index " + std::to_string(long(value) + 1) +
                        " is out of range (the file defines " + std::to_string(counts[kind]) + " " + statements[kind] +
                        " statements)" + consequence[kind];
        };
        for (Chunk& c : g_.chunks) {
            // Checking each corner is needed only when some index of the chunk is out of range.
            const bool check = c.bad_relative > 0 || std::size_t(c.max_index[0] + 1) > positions_ ||
                               std::size_t(c.max_index[1] + 1) > texcoords_ ||
                               std::size_t(c.max_index[2] + 1) > normals_;
            std::uint32_t begin = 0;
            for (Face& f : c.faces) {
                bool drop = false;
                for (std::uint32_t k = check ? begin : f.corner_end; k < f.corner_end; ++k) {
                    Corner& corner = c.corners[k];
                    if (corner.v == kBadIndex) {
                        drop = true;
                    } else if (corner.v < 0 || std::size_t(corner.v) >= positions_) {
                        out_of_range(0, corner.v, f.line);
                        drop = true;
                    }
                    if (corner.vt != kNoIndex && (corner.vt < 0 || std::size_t(corner.vt) >= texcoords_)) {
                        out_of_range(1, corner.vt, f.line);
                        corner.vt = kNoIndex;
                    }
                    if (corner.vn != kNoIndex && (corner.vn < 0 || std::size_t(corner.vn) >= normals_)) {
                        out_of_range(2, corner.vn, f.line);
                        corner.vn = kNoIndex;
                    }
                }
                const std::size_t n = f.corner_end - begin;
                begin = f.corner_end;
                if (drop) {
                    f.material = kDropped;
                    ++dropped_;
                    continue;
                }
                const int slot = f.material < 0 ? 0 : slot_of_usemtl[std::size_t(f.material)];
                f.material = slot;
                if (slot_set_.size() <= std::size_t(slot)) slot_set_.resize(std::size_t(slot) + 1, kNone);
                if (slot_set_[std::size_t(slot)] == kNone) {
                    slot_set_[std::size_t(slot)] = std::uint32_t(set_slot_.size());
                    set_slot_.push_back(std::size_t(slot));
                    set_count_.push_back(0);
                }
                set_count_[slot_set_[std::size_t(slot)]] += n - 2;
                triangles_ += n - 2;
                max_corners_ = std::max(max_corners_, n);
            }
        }
        for (const Repeated& r : bad_) r.emit(name_, mesh_.diagnostics);
    }

    void allocate() {
        if (triangles_ == 0) throw Error(name_, 0, "no faces left to draw (every face has an invalid vertex index)");
        if (triangles_ > std::numeric_limits<std::uint32_t>::max() / 3)
            throw Error(name_, 0, "too many triangles for 32-bit indices");
        reserve_huge(mesh_.indices, triangles_ * 3, triangles_ * 3);
        mesh_.indices.resize(triangles_ * 3);
        cursor_.resize(set_count_.size());
        std::size_t first = 0;
        for (std::size_t s = 0; s < set_count_.size(); ++s) {
            cursor_[s] = first * 3;
            // Slot 0 holds faces without a (known) material: they get the default material, appended last.
            const auto material = set_slot_[s] == 0 ? std::uint32_t(material_count_) : std::uint32_t(set_slot_[s] - 1);
            mesh_.sets.push_back({std::uint32_t(first * 3), std::uint32_t(set_count_[s] * 3), material});
            first += set_count_[s];
        }
        const std::size_t expected = positions_ + positions_ / 8;
        reserve_huge(mesh_.vertices, expected, positions_);  // usually no fewer vertices than positions
        reserve_huge(normal_state_, expected);
    }

    // Pass 2: vertices (deduplicated, in order of first use) and indices, each triangle into its material's range.
    void fill() {
        std::vector<glm::vec3> points;
        std::vector<std::uint32_t> local, scratch, vertex_of(max_corners_);
        for (const Chunk& c : g_.chunks) {
            std::uint32_t begin = 0;
            for (const Face& f : c.faces) {
                const Corner* corners = c.corners.data() + begin;
                const std::size_t n = f.corner_end - begin;
                begin = f.corner_end;
                if (f.material == kDropped) continue;
                // OBJ's rule (Blender's and three.js's too): a face outside every smoothing group (no `s` before
                // it, or `s off` / `s 0`) is flat; faces of one group are smoothed across their shared positions.
                const bool flat = f.group == 0;
                bool any_without_normal = false;
                for (std::size_t k = 0; k < n; ++k) any_without_normal |= corners[k].vn == kNoIndex;
                glm::vec3 face_normal(0.0f);
                if (n > 3 || (flat && any_without_normal)) {
                    points.resize(n);
                    for (std::size_t k = 0; k < n; ++k) points[k] = position(corners[k].v);
                    if (flat && any_without_normal) face_normal = newell(points.data(), n);
                }
                for (std::size_t k = 0; k < n; ++k) vertex_of[k] = vertex(corners[k], flat, f.group, face_normal);
                std::uint32_t* out = &mesh_.indices[cursor_[slot_set_[std::size_t(f.material)]]];
                if (n == 3) {
                    out[0] = vertex_of[0];
                    out[1] = vertex_of[1];
                    out[2] = vertex_of[2];
                } else {
                    local.clear();
                    const Triangulation how = triangulate(points.data(), n, local, scratch);
                    if (how == Triangulation::LargeFan) large_fans_.add(f.line, "");
                    if (how == Triangulation::FanFallback) fallbacks_.add(f.line, "");
                    for (std::size_t k = 0; k < local.size(); ++k) out[k] = vertex_of[local[k]];
                }
                cursor_[slot_set_[std::size_t(f.material)]] += 3 * (n - 2);
            }
        }
    }

    void finish() {
        mesh_.has_uvs = corners_with_uv_ > 0;
        mesh_.has_normals = corners_with_normal_ == corners_;
        if (mesh_.has_uvs && corners_with_uv_ < corners_)
            mesh_.diagnostics.warn(name_, 0,
                                   std::to_string(corners_ - corners_with_uv_) + " of " + std::to_string(corners_) +
                                       " face corners have no texture coordinates (they get uv 0 0)");
        if (corners_with_normal_ > 0 && corners_with_normal_ < corners_)
            mesh_.diagnostics.warn(name_, 0,
                                   std::to_string(corners_ - corners_with_normal_) + " of " + std::to_string(corners_) +
                                       " face corners have no normal (computed)");
        if (zero_normals_ > 0)
            mesh_.diagnostics.warn(name_, 0, std::to_string(zero_normals_) + " zero-length vn normals replaced by +Z");
        if (large_fans_.count)
            mesh_.diagnostics.warn(name_, large_fans_.line,
                                   std::to_string(large_fans_.count) + " concave faces with more than " +
                                       std::to_string(kMaxEarClipCorners) +
                                       " vertices triangulated as a fan (may cover too much)" +
                                       (large_fans_.count > 1 ? " (first one here)" : ""));
        if (fallbacks_.count)
            mesh_.diagnostics.warn(name_, fallbacks_.line,
                                   std::to_string(fallbacks_.count) +
                                       " self-intersecting or degenerate faces triangulated partly as a fan" +
                                       (fallbacks_.count > 1 ? " (first one here)" : ""));
        bool smooth = false;
        for (std::uint8_t s : normal_state_) smooth |= s == kNormalSmooth;
        if (smooth) smooth_normals();
    }

    bool uses_default_material() const { return !slot_set_.empty() && slot_set_[0] != kNone; }

private:
    glm::vec3 position(std::int32_t v) const {
        const float* p = &g_.positions[3 * std::size_t(v)];
        return {p[0], p[1], p[2]};
    }

    // Area-weighted normals for the vertices left smooth, shared by every vertex of one position and one smoothing
    // group whatever its uv (a uv seam is no crease): each vertex sums its triangles' normals in index order, then
    // the sums of one position's vertices of one group are joined along that position's chain (head_, key.next), in
    // chain order. Vertices of one position in different groups keep their own sums: the groups meet at a crease.
    void smooth_normals() {
        const std::size_t n = mesh_.vertices.size();
        const ZeroedArray<glm::vec3> sum(n);
        for (std::size_t t = 0; t + 2 < mesh_.indices.size(); t += 3) {
            const std::uint32_t i0 = mesh_.indices[t], i1 = mesh_.indices[t + 1], i2 = mesh_.indices[t + 2];
            if ((normal_state_[i0] | normal_state_[i1] | normal_state_[i2]) != kNormalSmooth) continue;
            const glm::vec3& p0 = mesh_.vertices[i0].position;
            // The cross product's length is twice the area: summing it weights each face by its area.
            const glm::vec3 face = glm::cross(mesh_.vertices[i1].position - p0, mesh_.vertices[i2].position - p0);
            if (!std::isfinite(face.x + face.y + face.z)) continue;
            sum[i0] += face;
            sum[i1] += face;
            sum[i2] += face;
        }
        const auto next = [&](std::uint32_t v) { return key_of(mesh_.vertices[v]).next; };
        for (std::size_t p = 0; p < positions_; ++p) {
            for (std::uint32_t v = head_[p]; v != kNone; v = next(v)) {
                if (normal_state_[v] != kNormalSmooth) continue;
                const std::uint32_t group = key_of(mesh_.vertices[v]).group;
                glm::vec3 total = sum[v];
                bool shared = false;
                for (std::uint32_t w = next(v); w != kNone; w = next(w))
                    if (normal_state_[w] == kNormalSmooth && key_of(mesh_.vertices[w]).group == group) {
                        total += sum[w];
                        shared = true;
                    }
                const glm::vec3 normal = usable(total) ? glm::normalize(total) : glm::vec3(0.0f, 0.0f, 1.0f);
                mesh_.vertices[v].normal = normal;
                normal_state_[v] = kNormalDone;
                if (!shared) continue;
                for (std::uint32_t w = next(v); w != kNone; w = next(w))
                    if (normal_state_[w] == kNormalSmooth && key_of(mesh_.vertices[w]).group == group) {
                        mesh_.vertices[w].normal = normal;
                        normal_state_[w] = kNormalDone;
                    }
            }
        }
    }

    static glm::vec3 newell(const glm::vec3* p, std::size_t n) {
        glm::vec3 normal(0.0f);
        for (std::size_t i = 0; i < n; ++i) normal += glm::cross(p[i], p[(i + 1) % n]);
        return usable(normal) ? glm::normalize(normal) : glm::vec3(0.0f, 0.0f, 1.0f);
    }

    std::uint32_t vertex(const Corner& c, bool flat, std::uint32_t group, const glm::vec3& face_normal) {
        CornerKey key;
        key.uv = c.vt;
        key.normal = c.vn;
        if (c.vn == kNoIndex) key.group = flat ? kFlat : group;
        ++corners_;
        if (c.vt != kNoIndex) ++corners_with_uv_;
        if (c.vn != kNoIndex) ++corners_with_normal_;

        // Candidates share the position index: walk that position's chain.
        std::uint32_t& head = head_[std::size_t(c.v)];
        for (std::uint32_t v = head; v != kNone;) {
            const Vertex& candidate = mesh_.vertices[v];
            const CornerKey k = key_of(candidate);
            if (k.uv == key.uv && k.normal == key.normal && k.group == key.group &&
                (key.group != kFlat || candidate.normal == face_normal))
                return v;
            v = k.next;
        }

        if (mesh_.vertices.size() >= kNone) throw Error(name_, 0, "too many vertices for 32-bit indices");
        const auto index = std::uint32_t(mesh_.vertices.size());
        Vertex vert;
        vert.position = position(c.v);
        if (c.vt != kNoIndex) {
            const float* t = &g_.texcoords[2 * std::size_t(c.vt)];
            vert.uv = {t[0], t[1]};
        }
        std::uint8_t state = kNormalDone;
        if (c.vn != kNoIndex) {
            const float* n = &g_.normals[3 * std::size_t(c.vn)];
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
        key.next = head;
        vert.tangent = std::bit_cast<glm::vec4>(key);
        mesh_.vertices.push_back(vert);
        normal_state_.push_back(state);
        head = index;
        return index;
    }

    Geometry& g_;
    const std::size_t material_count_;
    const std::string& name_;
    MeshData& mesh_;
    const std::size_t positions_, texcoords_, normals_;

    std::vector<std::uint32_t> slot_set_;  // material slot (id + 1, 0 = none) -> set index
    std::vector<std::size_t> set_slot_;    // set index -> material slot
    std::vector<std::size_t> set_count_;   // triangles per set
    std::vector<std::size_t> cursor_;      // next index to write per set
    std::size_t triangles_ = 0, dropped_ = 0, max_corners_ = 3;
    Repeated bad_[3], large_fans_, fallbacks_;

    HugeVector<std::uint32_t> head_;  // per position index: latest vertex using it
    std::vector<std::uint8_t> normal_state_;
    std::size_t corners_ = 0, corners_with_uv_ = 0, corners_with_normal_ = 0, zero_normals_ = 0;
};

// usemtl statement -> material slot (id + 1; 0 = the default material), warning once per unknown name.
std::vector<int> resolve_usemtls(const Geometry& g, const MaterialLibrary& lib, const std::string& name,
                                 Diagnostics& diag) {
    std::vector<int> slots(g.usemtls.size(), 0);
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < g.usemtls.size(); ++i) {
        const Statement& u = g.usemtls[i];
        auto known = lib.ids.find(u.text);
        slots[i] = known == lib.ids.end() ? 0 : known->second + 1;
        if (known != lib.ids.end() || !seen.emplace(u.text, u.line).second) continue;
        if (u.text.empty())
            diag.warn(name, u.line, "usemtl without a name: the default material is used");
        else
            diag.warn(name, u.line,
                      "usemtl " + text::printable(u.text) +
                          ": no such material in the MTL files; the default material is used");
    }
    return slots;
}

}  // namespace

void build_mesh(Geometry& geometry, MaterialLibrary library, bool compute_tangents_too, int threads,
                const std::string& name, MeshData& mesh) {
    const std::vector<int> slots = resolve_usemtls(geometry, library, name, mesh.diagnostics);
    bool uses_default_material = false;
    {
        Builder builder(geometry, library.materials.size(), name, mesh);
        builder.count(slots);
        builder.allocate();
        builder.fill();
        builder.finish();
        uses_default_material = builder.uses_default_material();
    }
    // The parsed arrays and the builder's tables are done with: freed before the tangents need their memory.
    geometry = Geometry{};

    mesh.materials = std::move(library.materials);
    if (uses_default_material) {
        Material fallback;
        bool taken = false;
        for (const auto& m : mesh.materials) taken |= m.name == fallback.name;
        if (taken) fallback.name = "(default)";
        mesh.materials.push_back(std::move(fallback));
    }
    if (compute_tangents_too) {
        compute_tangents(mesh, threads);
    } else {
        const glm::vec4 none = Vertex{}.tangent;  // the de-duplication keys are done with
        for (Vertex& v : mesh.vertices) v.tangent = none;
    }
    compute_bounds(mesh);
}

}  // namespace lucerna::obj
