// MikkTSpace, written from the published description of the algorithm (Mikkelsen 2008, "Simulation of Wrinkled
// Surfaces Revisited") and the behaviour of its reference implementation: same welding, orientation groups, edge
// neighbours, sub-groups and angle weighting, so tangents agree with tools that bake normal maps with it. Quads are
// not special-cased (we only see triangles), and corners no group reaches get a tangent perpendicular to the normal
// instead of the reference's fixed (1, 0, 0).
#include "assets/mikktspace.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace lucerna {

namespace {

bool not_zero(float x) {
    return std::fabs(x) > FLT_MIN;
}

glm::vec3 normalize_safe(const glm::vec3& v) {
    const float len = glm::length(v);
    return not_zero(len) ? v / len : v;
}

glm::vec3 project(const glm::vec3& v, const glm::vec3& n) {
    return normalize_safe(v - glm::dot(n, v) * n);
}

glm::vec3 any_perpendicular(const glm::vec3& n) {
    const glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = a - glm::dot(a, n) * n;
    return glm::length(t) > 0.0f ? glm::normalize(t) : glm::vec3(1, 0, 0);
}

// Exact identity of a vertex for welding (-0 and +0 are the same, as for float comparison).
struct WeldKey {
    float v[8];
    bool operator==(const WeldKey& o) const {
        for (int i = 0; i < 8; ++i)
            if (!(v[i] == o.v[i]) && !(v[i] != v[i] && o.v[i] != o.v[i])) return false;
        return true;
    }
};
struct WeldHash {
    std::size_t operator()(const WeldKey& k) const {
        std::size_t h = 1469598103934665603ull;
        for (float f : k.v) {
            if (f == 0.0f) f = 0.0f;
            std::uint32_t bits;
            std::memcpy(&bits, &f, 4);
            h = (h ^ bits) * 1099511628211ull;
        }
        return h;
    }
};

struct Tri {
    int w[3] = {-1, -1, -1};         // welded vertex ids
    int neighbor[3] = {-1, -1, -1};  // triangle across edge i (corner i to corner i+1)
    int group[3] = {-1, -1, -1};
    glm::vec3 os{0.0f}, ot{0.0f};  // UV derivative directions (normalized, sign-corrected)
    bool orient = false;           // UV mapping preserves orientation
    bool any = true;               // degenerate UVs: joins any group, contributes nothing
    bool degenerate = false;       // degenerate positions: takes its tangents from good triangles
};

struct Group {
    int vertex = -1;
    bool orient = false;
    std::size_t first = 0, count = 0;  // range in Generator::group_tris_ (a group is built in one go)
};

class Generator {
public:
    Generator(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices, std::size_t first,
              std::size_t count)
        : vertices_(vertices), indices_(indices), first_(first), tri_count_(count / 3) {}

    std::vector<glm::vec4> run() {
        weld();
        init_triangles();
        build_neighbors();
        build_groups();
        return tangent_spaces();
    }

private:
    const Vertex& rep(int w) const { return vertices_[reps_[std::size_t(w)]]; }
    glm::vec3 normal(int w) const { return normalize_safe(rep(w).normal); }

    void weld() {
        std::unordered_map<WeldKey, int, WeldHash> ids;
        ids.reserve(tri_count_);
        tris_.resize(tri_count_);
        // Hash each vertex index once; corners sharing an index share its welded id.
        std::unordered_map<std::uint32_t, int> by_index;
        std::vector<int> cache;
        const bool dense = vertices_.size() <= tri_count_ * 6 + 64;
        if (dense) cache.assign(vertices_.size(), -1);
        for (std::size_t f = 0; f < tri_count_; ++f)
            for (int i = 0; i < 3; ++i) {
                const std::uint32_t index = indices_[first_ + f * 3 + std::size_t(i)];
                int* slot = dense ? &cache[index] : &by_index.try_emplace(index, -1).first->second;
                if (*slot < 0) {
                    const Vertex& v = vertices_[index];
                    const WeldKey key{
                        {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y}};
                    auto [it, fresh] = ids.try_emplace(key, int(reps_.size()));
                    if (fresh) reps_.push_back(index);
                    *slot = it->second;
                }
                tris_[f].w[i] = *slot;
            }
    }

    void init_triangles() {
        for (Tri& t : tris_) {
            const glm::vec3 p0 = rep(t.w[0]).position, p1 = rep(t.w[1]).position, p2 = rep(t.w[2]).position;
            t.degenerate = t.w[0] == t.w[1] || t.w[0] == t.w[2] || t.w[1] == t.w[2] || p0 == p1 || p0 == p2 || p1 == p2;
            if (t.degenerate) continue;
            const glm::vec2 t0 = rep(t.w[0]).uv, t1 = rep(t.w[1]).uv, t2 = rep(t.w[2]).uv;
            const float t21x = t1.x - t0.x, t21y = t1.y - t0.y, t31x = t2.x - t0.x, t31y = t2.y - t0.y;
            const glm::vec3 d1 = p1 - p0, d2 = p2 - p0;
            const float signed_area = t21x * t31y - t21y * t31x;
            glm::vec3 os = t31y * d1 - t21y * d2;   // direction of +u
            glm::vec3 ot = -t31x * d1 + t21x * d2;  // direction of +v
            t.orient = signed_area > 0.0f;
            if (not_zero(signed_area)) {
                const float abs_area = std::fabs(signed_area);
                const float len_os = glm::length(os), len_ot = glm::length(ot);
                const float sign = t.orient ? 1.0f : -1.0f;
                if (not_zero(len_os)) os *= sign / len_os;
                if (not_zero(len_ot)) ot *= sign / len_ot;
                // Usable only where both derivative magnitudes are non-zero.
                if (not_zero(len_os / abs_area) && not_zero(len_ot / abs_area)) t.any = false;
            }
            t.os = os;
            t.ot = ot;
        }
    }

    // Pairs each directed edge a->b with the first later triangle holding b->a (consistent winding only). Edges are
    // sorted by (undirected edge, triangle), so the pairing order is the reference's.
    void build_neighbors() {
        struct Edge {
            std::uint64_t key;
            int tri, edge;
        };
        std::vector<Edge> edges;
        edges.reserve(tris_.size() * 3);
        for (std::size_t f = 0; f < tris_.size(); ++f) {
            if (tris_[f].degenerate) continue;
            for (int i = 0; i < 3; ++i) {
                const auto a = std::uint32_t(tris_[f].w[i]), b = std::uint32_t(tris_[f].w[(i + 1) % 3]);
                edges.push_back({(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), int(f), i});
            }
        }
        std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
            return x.key != y.key ? x.key < y.key : x.tri != y.tri ? x.tri < y.tri : x.edge < y.edge;
        });
        for (std::size_t e = 0; e < edges.size(); ++e) {
            Tri& t = tris_[std::size_t(edges[e].tri)];
            const int i = edges[e].edge;
            if (t.neighbor[i] >= 0) continue;
            const int a = t.w[i], b = t.w[(i + 1) % 3];
            for (std::size_t k = e + 1; k < edges.size() && edges[k].key == edges[e].key; ++k) {
                Tri& u = tris_[std::size_t(edges[k].tri)];
                const int j = edges[k].edge;
                if (u.neighbor[j] >= 0 || u.w[j] != b || u.w[(j + 1) % 3] != a) continue;
                t.neighbor[i] = edges[k].tri;
                u.neighbor[j] = edges[e].tri;
                break;
            }
        }
    }

    static int corner_of(const Tri& t, int w) {
        for (int i = 0; i < 3; ++i)
            if (t.w[i] == w) return i;
        return -1;
    }

    // Grows group g around its vertex through edge neighbours with the same orientation (depth first, in the
    // reference's visiting order: the first triangle to reach a degenerate-UV triangle decides its orientation).
    void grow(int g, int start_left, int start_right) {
        std::vector<int> stack;
        if (start_right >= 0) stack.push_back(start_right);
        if (start_left >= 0) stack.push_back(start_left);
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            Tri& t = tris_[std::size_t(f)];
            Group& group = groups_[std::size_t(g)];
            const int i = corner_of(t, group.vertex);
            if (i < 0 || t.group[i] >= 0) continue;
            if (t.any && t.group[0] < 0 && t.group[1] < 0 && t.group[2] < 0) t.orient = group.orient;
            if (t.orient != group.orient) continue;
            group_tris_.push_back(f);
            ++group.count;
            t.group[i] = g;
            if (t.neighbor[(i + 2) % 3] >= 0) stack.push_back(t.neighbor[(i + 2) % 3]);
            if (t.neighbor[i] >= 0) stack.push_back(t.neighbor[i]);
        }
    }

    void build_groups() {
        for (std::size_t f = 0; f < tris_.size(); ++f) {
            if (tris_[f].degenerate || tris_[f].any) continue;
            for (int i = 0; i < 3; ++i) {
                if (tris_[f].group[i] >= 0) continue;
                const int g = int(groups_.size());
                groups_.push_back({tris_[f].w[i], tris_[f].orient, group_tris_.size(), 1});
                group_tris_.push_back(int(f));
                tris_[f].group[i] = g;
                grow(g, tris_[f].neighbor[i], tris_[f].neighbor[(i + 2) % 3]);
            }
        }
    }

    // Angle-weighted average over `members` at the group's vertex.
    glm::vec3 evaluate(const std::vector<int>& members, int vertex) const {
        glm::vec3 sum(0.0f);
        for (int f : members) {
            const Tri& t = tris_[std::size_t(f)];
            if (t.any) continue;
            const int i = corner_of(t, vertex);
            const glm::vec3 n = normal(vertex);
            const glm::vec3 os = project(t.os, n);
            const glm::vec3 p0 = rep(t.w[(i + 2) % 3]).position, p1 = rep(t.w[i]).position,
                            p2 = rep(t.w[(i + 1) % 3]).position;
            const glm::vec3 e1 = project(p0 - p1, n), e2 = project(p2 - p1, n);
            const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            sum += angle * os;
        }
        return normalize_safe(sum);
    }

    std::vector<glm::vec4> tangent_spaces() const {
        std::vector<glm::vec4> out(tri_count_ * 3, glm::vec4(0.0f));
        std::vector<bool> done(tri_count_ * 3, false);
        constexpr float kThresholdCos = -1.0f;  // cos(180 degrees): the reference's default angular threshold
        std::vector<glm::vec3> os, ot;          // per member, projected into the group vertex's normal plane
        std::vector<std::vector<int>> subgroups;
        std::vector<glm::vec3> subgroup_tangents;
        std::vector<int> members, tris;
        for (const Group& group : groups_) {
            const glm::vec3 n = normal(group.vertex);
            tris.assign(group_tris_.begin() + std::ptrdiff_t(group.first),
                        group_tris_.begin() + std::ptrdiff_t(group.first + group.count));
            os.clear();
            ot.clear();
            for (int f : tris) {
                os.push_back(project(tris_[std::size_t(f)].os, n));
                ot.push_back(project(tris_[std::size_t(f)].ot, n));
            }
            auto joins = [&](std::size_t a, std::size_t b) {
                return tris_[std::size_t(tris[a])].any || tris_[std::size_t(tris[b])].any || a == b ||
                       (glm::dot(os[a], os[b]) > kThresholdCos && glm::dot(ot[a], ot[b]) > kThresholdCos);
            };
            // Usual case (the default threshold admits everything but exactly opposite tangents): one sub-group
            // holding the whole group.
            bool one_subgroup = true;
            for (std::size_t a = 0; a < tris.size() && one_subgroup; ++a)
                for (std::size_t b = 0; b < tris.size() && one_subgroup; ++b) one_subgroup = joins(a, b);
            if (one_subgroup) {
                members = tris;
                std::sort(members.begin(), members.end());
                const glm::vec4 t(evaluate(members, group.vertex), group.orient ? 1.0f : -1.0f);
                for (int f : tris) {
                    const std::size_t corner =
                        std::size_t(f) * 3 + std::size_t(corner_of(tris_[std::size_t(f)], group.vertex));
                    out[corner] = t;
                    done[corner] = true;
                }
                continue;
            }
            subgroups.clear();
            subgroup_tangents.clear();
            for (std::size_t a = 0; a < tris.size(); ++a) {
                const int f = tris[a];
                const Tri& t = tris_[std::size_t(f)];
                // Members: triangles whose tangents are within the angular threshold (or that join anything).
                members.clear();
                for (std::size_t b = 0; b < tris.size(); ++b)
                    if (joins(a, b)) members.push_back(tris[b]);
                std::sort(members.begin(), members.end());
                std::size_t s = 0;
                while (s < subgroups.size() && subgroups[s] != members) ++s;
                if (s == subgroups.size()) {
                    subgroup_tangents.push_back(evaluate(members, group.vertex));
                    subgroups.push_back(members);
                }
                const std::size_t corner = std::size_t(f) * 3 + std::size_t(corner_of(t, group.vertex));
                out[corner] = glm::vec4(subgroup_tangents[s], group.orient ? 1.0f : -1.0f);
                done[corner] = true;
            }
        }
        // Degenerate triangles copy the tangent of the first good corner with the same welded vertex.
        std::vector<std::size_t> first_corner;
        constexpr std::size_t kNone = ~std::size_t(0);
        for (std::size_t c = 0; c < out.size(); ++c) {
            if (done[c]) continue;
            const int w = tris_[c / 3].w[c % 3];
            if (tris_[c / 3].degenerate) {
                if (first_corner.empty()) {
                    first_corner.assign(reps_.size(), kNone);
                    for (std::size_t k = out.size(); k-- > 0;)
                        if (done[k]) first_corner[std::size_t(tris_[k / 3].w[k % 3])] = k;
                }
                if (first_corner[std::size_t(w)] != kNone) {
                    out[c] = out[first_corner[std::size_t(w)]];
                    continue;
                }
            }
            out[c] = glm::vec4(any_perpendicular(normal(w)), 1.0f);
        }
        // Also NaN (found by fuzz_gltf: zero normals with positions whose squares underflow).
        for (glm::vec4& t : out)
            if (!(glm::length(glm::vec3(t)) >= 0.5f))
                t = glm::vec4(any_perpendicular(glm::vec3(0, 0, 1)), t.w < 0.0f ? -1.0f : 1.0f);
        return out;
    }

    const std::vector<Vertex>& vertices_;
    const std::vector<std::uint32_t>& indices_;
    std::size_t first_, tri_count_;
    std::vector<std::uint32_t> reps_;
    std::vector<Tri> tris_;
    std::vector<Group> groups_;
    std::vector<int> group_tris_;
};

}  // namespace

std::vector<glm::vec4> mikktspace_corner_tangents(const std::vector<Vertex>& vertices,
                                                  const std::vector<std::uint32_t>& indices, std::size_t first,
                                                  std::size_t count) {
    return Generator(vertices, indices, first, count - count % 3).run();
}

std::size_t apply_mikktspace_tangents(std::vector<Vertex>& vertices, std::vector<std::uint32_t>& indices,
                                      std::size_t first, std::size_t count, std::vector<std::uint32_t>* origin) {
    count -= count % 3;
    const std::vector<glm::vec4> corners = mikktspace_corner_tangents(vertices, indices, first, count);
    // First tangent given to each vertex; a corner that disagrees gets (or reuses) a copy of the vertex.
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> copies;  // original -> [itself, copies...]
    std::vector<bool> assigned(vertices.size(), false);
    const std::size_t before = vertices.size();
    for (std::size_t c = 0; c < count; ++c) {
        const std::uint32_t v = indices[first + c];
        const glm::vec4& t = corners[c];
        if (!assigned[v]) {
            assigned[v] = true;
            vertices[v].tangent = t;
            continue;
        }
        if (vertices[v].tangent == t) continue;
        auto& list = copies[v];
        std::uint32_t found = v;
        for (std::uint32_t k : list)
            if (vertices[k].tangent == t) found = k;
        if (found == v) {
            Vertex copy = vertices[v];
            copy.tangent = t;
            found = std::uint32_t(vertices.size());
            vertices.push_back(copy);
            if (origin) origin->push_back((*origin)[v]);
            list.push_back(found);
        }
        indices[first + c] = found;
    }
    return vertices.size() - before;
}

std::size_t compute_mikktspace_tangents(MeshData& mesh) {
    const std::size_t added = apply_mikktspace_tangents(mesh.vertices, mesh.indices, 0, mesh.indices.size());
    mesh.has_tangents = true;
    return added;
}

}  // namespace lucerna
