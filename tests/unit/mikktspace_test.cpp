// MikkTSpace properties on small meshes: tangents follow +u, are unit and orthogonal to the normals, mirrored UVs
// flip w, a planar quad gives the same tangents whichever diagonal splits it, UV seams are handled per side, and a
// vertex shared by triangles of opposite UV orientation is split.
#include "assets/mikktspace.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "assets/obj_loader.hpp"

namespace lucerna {
namespace {

Vertex vtx(glm::vec3 p, glm::vec2 uv, glm::vec3 n = {0, 0, 1}) {
    Vertex v;
    v.position = p;
    v.uv = uv;
    v.normal = n;
    return v;
}

// Unit quad in z = 0 with UVs from `uv(x, y)`, split along the (0,0)-(1,1) diagonal or the other one.
template <typename F>
MeshData quad(F uv, bool other_diagonal) {
    MeshData m;
    for (glm::vec2 p : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)})
        m.vertices.push_back(vtx({p, 0}, uv(p)));
    m.indices =
        other_diagonal ? std::vector<std::uint32_t>{0, 1, 3, 1, 2, 3} : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
    return m;
}

void expect_near(glm::vec4 a, glm::vec4 b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
    EXPECT_EQ(a.w, b.w);
}

TEST(MikkTSpace, TangentFollowsPlusU) {
    MeshData m = quad([](glm::vec2 p) { return p; }, false);
    EXPECT_EQ(compute_mikktspace_tangents(m), 0u);
    for (const Vertex& v : m.vertices) expect_near(v.tangent, {1, 0, 0, 1});
    EXPECT_TRUE(m.has_tangents);
}

TEST(MikkTSpace, RotatedUvsRotateTheTangent) {
    // u runs along +Y, v along -X: T = +Y, B = -X = w * cross(Z, Y) = w * (-X) -> w = +1.
    MeshData m = quad([](glm::vec2 p) { return glm::vec2(p.y, 1.0f - p.x); }, false);
    compute_mikktspace_tangents(m);
    for (const Vertex& v : m.vertices) expect_near(v.tangent, {0, 1, 0, 1});
}

TEST(MikkTSpace, MirroredUvsFlipW) {
    MeshData m = quad([](glm::vec2 p) { return glm::vec2(1.0f - p.x, p.y); }, false);
    compute_mikktspace_tangents(m);
    for (const Vertex& v : m.vertices) {
        expect_near(v.tangent, {-1, 0, 0, -1});
        // Bitangent still follows +v (+Y).
        const glm::vec3 b = v.tangent.w * glm::cross(v.normal, glm::vec3(v.tangent));
        EXPECT_NEAR(b.y, 1.0f, 1e-5f);
    }
}

TEST(MikkTSpace, EitherDiagonalGivesTheSameTangents) {
    // A skewed but affine UV mapping: each triangle's derivative is the same, so the split must not matter.
    auto uv = [](glm::vec2 p) { return glm::vec2(0.8f * p.x + 0.3f * p.y, -0.2f * p.x + 0.9f * p.y); };
    MeshData a = quad(uv, false), b = quad(uv, true);
    compute_mikktspace_tangents(a);
    compute_mikktspace_tangents(b);
    for (std::size_t i = 0; i < 4; ++i) expect_near(a.vertices[i].tangent, b.vertices[i].tangent);
}

TEST(MikkTSpace, UnitAndOrthogonalToNormalsOnACurvedMesh) {
    // A quarter cylinder band with smooth normals and UVs (angle, height); 8 x 2 quads.
    MeshData m;
    const int segs = 8;
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= segs; ++i) {
            const float a = 1.5707963f * float(i) / segs;
            const glm::vec3 n(std::cos(a), 0.0f, std::sin(a));
            m.vertices.push_back(vtx(n + glm::vec3(0, float(j), 0), {float(i) / segs, float(j) / 2}, n));
        }
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < segs; ++i) {
            const std::uint32_t k = std::uint32_t(j * (segs + 1) + i);
            m.indices.insert(m.indices.end(), {k, k + segs + 1, k + 1, k + 1, k + segs + 1, k + segs + 2});
        }
    compute_mikktspace_tangents(m);
    for (const Vertex& v : m.vertices) {
        const glm::vec3 t(v.tangent);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-5f);
        // +u runs around the cylinder: tangent = d(position)/d(angle) direction = (-sin, 0, cos).
        EXPECT_NEAR(glm::dot(t, glm::vec3(-v.normal.z, 0, v.normal.x)), 1.0f, 1e-4f);
    }
}

TEST(MikkTSpace, UvSeamSidesAreIndependent) {
    // Two triangles sharing positions along x = 1 but with split vertices: left side UVs normal, right mirrored.
    MeshData m;
    m.vertices = {vtx({0, 0, 0}, {0, 0}),    vtx({1, 0, 0}, {1, 0}),    vtx({1, 1, 0}, {1, 1}),
                  vtx({1, 0, 0}, {1, 0.5f}), vtx({2, 0, 0}, {0, 0.5f}), vtx({1, 1, 0}, {1, 1.5f})};
    m.indices = {0, 1, 2, 3, 4, 5};
    EXPECT_EQ(compute_mikktspace_tangents(m), 0u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(m.vertices[std::size_t(i)].tangent.w, 1.0f);
    for (int i = 3; i < 6; ++i) {
        EXPECT_EQ(m.vertices[std::size_t(i)].tangent.w, -1.0f);
        EXPECT_NEAR(m.vertices[std::size_t(i)].tangent.x, -1.0f, 1e-5f);
    }
}

TEST(MikkTSpace, VertexSharedByOppositeOrientationsIsSplit) {
    // Triangles (A, B, C) and (A, C, D) share A and C (same index, same UV); the second's UVs are folded back.
    MeshData m;
    m.vertices = {vtx({0, 0, 0}, {0, 0}), vtx({1, 0, 0}, {1, 0}), vtx({0, 1, 0}, {0, 1}), vtx({-1, 0, 0}, {1, 0})};
    m.indices = {0, 1, 2, 0, 2, 3};
    const auto corners = mikktspace_corner_tangents(m.vertices, m.indices, 0, 6);
    EXPECT_EQ(corners[0].w, 1.0f);
    EXPECT_EQ(corners[3].w, -1.0f);                 // A in the folded triangle
    EXPECT_EQ(compute_mikktspace_tangents(m), 2u);  // A and C get copies
    EXPECT_EQ(m.vertices.size(), 6u);
    EXPECT_NE(m.indices[3], 0u);
    EXPECT_EQ(m.vertices[m.indices[3]].tangent.w, -1.0f);
    EXPECT_EQ(m.vertices[m.indices[3]].position, glm::vec3(0, 0, 0));
}

TEST(MikkTSpace, DegenerateInputStaysFinite) {
    MeshData m;
    m.vertices = {
        vtx({0, 0, 0}, {0, 0}),       vtx({0, 0, 0}, {1, 0}),       vtx({1, 1, 0}, {1, 1}),         // zero-area
        vtx({0, 0, 0}, {0.5f, 0.5f}), vtx({1, 0, 0}, {0.5f, 0.5f}), vtx({0, 1, 0}, {0.5f, 0.5f})};  // zero UV area
    m.indices = {0, 1, 2, 3, 4, 5};
    compute_mikktspace_tangents(m);
    for (const Vertex& v : m.vertices) {
        EXPECT_TRUE(std::isfinite(v.tangent.x) && std::isfinite(v.tangent.y) && std::isfinite(v.tangent.z));
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    }
}

// Found by fuzz_gltf (a mutated .glb): zero normals with coordinates from 1e-18 to 1e+33, whose squares underflow or
// overflow, gave NaN tangents.
TEST(MikkTSpace, ZeroNormalsAndExtremeCoordinatesStayFinite) {
    MeshData m;
    const glm::vec3 zero(0.0f);
    m.vertices = {vtx({0x1.58ba6p-59f, 0x1.dcd2dap-59f, 0x1.60b674p-35f}, {0x1.586c64p-59f, -0x1.eadec6p+93f}, zero),
                  vtx({0x1.60586p-35f, 0x1.60586p-35f, 0x1.58ba6p-59f}, {0x1.7444e8p-25f, -0x1.e84458p+115f}, zero),
                  vtx({0x1.e0f2e8p+75f, 0x1.447444p+45f, 0x1.66868ap-59f}, {0x1.44caep-11f, -0x1.88ac44p+7f}, zero),
                  vtx({0x1.caccccp+101f, 0x1.cad2acp+111f, 0x1.687444p-39f}, {0x1.040732p-91f, 1.0f}, zero)};
    m.indices = {0, 1, 2, 3, 3, 3};
    compute_mikktspace_tangents(m);
    for (const Vertex& v : m.vertices) {
        EXPECT_TRUE(std::isfinite(v.tangent.x) && std::isfinite(v.tangent.y) && std::isfinite(v.tangent.z));
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    }
}

TEST(MikkTSpace, ObjLoaderOffersItAsTheVertexTangentMethod) {
    const std::string obj =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";  // u mirrored: +u along -X
    ObjLoadOptions options;
    options.tangent_method = VertexTangents::MikkTSpace;
    const MeshData m = load_obj_from_string(obj, "mirror.obj", ".", options);
    EXPECT_TRUE(m.has_tangents);
    for (const Vertex& v : m.vertices) expect_near(v.tangent, {-1, 0, 0, -1});
}

}  // namespace
}  // namespace lucerna
