// Normals, tangent frames, bounds and set ranges on meshes built in code.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/mesh_data.hpp"

namespace lucerna {
namespace {

// A grid in the plane spanned by `ax` and `ay` with normal `n`; uv = uv_map(i, j) for grid coordinates in [0, 1].
template <typename UvMap>
MeshData plane(glm::vec3 ax, glm::vec3 ay, glm::vec3 n, UvMap uv_map, int cells = 3) {
    MeshData mesh;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            Vertex v;
            const float s = float(i) / cells, t = float(j) / cells;
            v.position = ax * s + ay * t;
            v.normal = n;
            v.uv = uv_map(s, t);
            mesh.vertices.push_back(v);
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const std::uint32_t a = j * (cells + 1) + i, b = a + 1, c = a + cells + 1, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    return mesh;
}

void expect_frame(const Vertex& v, glm::vec3 tangent, float w) {
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), tangent), 1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(v.tangent.w, w);
}

TEST(Tangents, MatchTheAnalyticTangentOfAPlane) {
    // uv = (x, y) on the z = 0 plane: T = +x, B = +y = cross(N, T), handedness +1.
    MeshData mesh = plane({2, 0, 0}, {0, 2, 0}, {0, 0, 1}, [](float s, float t) { return glm::vec2(s, t); });
    compute_tangents(mesh);
    EXPECT_TRUE(mesh.has_tangents);
    for (const Vertex& v : mesh.vertices) expect_frame(v, {1, 0, 0}, 1.0f);

    // Non-uniform tiling and a plane in xz: uv = (3x, -2z) with N = +y. T = +x, dP/dv = -z = cross(+y, +x) -> +1.
    MeshData xz = plane({1, 0, 0}, {0, 0, 1}, {0, 1, 0}, [](float s, float t) { return glm::vec2(3 * s, -2 * t); });
    compute_tangents(xz);
    for (const Vertex& v : xz.vertices) expect_frame(v, {1, 0, 0}, 1.0f);
}

TEST(Tangents, HandednessFlipsOnMirroredUvs) {
    MeshData mirrored = plane({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, [](float s, float t) { return glm::vec2(1 - s, t); });
    compute_tangents(mirrored);
    for (const Vertex& v : mirrored.vertices) expect_frame(v, {-1, 0, 0}, -1.0f);

    MeshData flipped_v = plane({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, [](float s, float t) { return glm::vec2(s, -t); });
    compute_tangents(flipped_v);
    for (const Vertex& v : flipped_v.vertices) expect_frame(v, {1, 0, 0}, -1.0f);
}

TEST(Tangents, AreUnitAndOrthogonalToCurvedNormals) {
    // A cylinder patch: smooth normals vary per vertex.
    MeshData mesh;
    const int n = 16;
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= n; ++i) {
            const float a = float(i) / n * 3.0f;
            Vertex v;
            v.position = {std::cos(a), std::sin(a), float(j)};
            v.normal = {std::cos(a), std::sin(a), 0.0f};
            v.uv = {float(i) / n, float(j) / 4};
            mesh.vertices.push_back(v);
        }
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    compute_tangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 t(v.tangent);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-5f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    }
}

TEST(Tangents, DegenerateUvsStillGiveAPerpendicularUnitTangent) {
    MeshData mesh = plane(
        {1, 0, 0}, {0, 1, 0}, glm::normalize(glm::vec3(1, 1, 1)), [](float, float) { return glm::vec2(0.5f); }, 1);
    compute_tangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
    }
}

TEST(Normals, AreAreaWeightedAndCanBeRestricted) {
    // Vertex 0 is shared by a large triangle in z = 0 and a small one in x = 0.
    MeshData mesh;
    for (glm::vec3 p :
         {glm::vec3(0, 0, 0), glm::vec3(10, 0, 0), glm::vec3(0, 10, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
        Vertex v;
        v.position = p;
        v.normal = {7, 7, 7};
        mesh.vertices.push_back(v);
    }
    mesh.indices = {0, 1, 2, 0, 3, 4};
    compute_normals(mesh);
    const glm::vec3 expected = glm::normalize(glm::vec3(1, 0, 100));  // areas 50 and 0.5
    EXPECT_NEAR(glm::dot(mesh.vertices[0].normal, expected), 1.0f, 1e-6f);
    EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 0, 1));

    for (auto& v : mesh.vertices) v.normal = {7, 7, 7};
    compute_normals(mesh, {0, 1, 0, 0, 0});
    EXPECT_EQ(mesh.vertices[0].normal, glm::vec3(7, 7, 7));
    EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 0, 1));
}

TEST(Normals, DegenerateTrianglesGiveADefaultNormal) {
    MeshData mesh;
    mesh.vertices.resize(3);  // all at the origin
    mesh.indices = {0, 1, 2};
    compute_normals(mesh);
    for (const Vertex& v : mesh.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
}

TEST(MeshData, BoundsAndSetInfos) {
    MeshData mesh;
    compute_bounds(mesh);
    EXPECT_EQ(mesh.bounds.min, glm::vec3(0.0f));
    for (glm::vec3 p : {glm::vec3(-1, 2, 3), glm::vec3(4, -5, 6)}) {
        Vertex v;
        v.position = p;
        mesh.vertices.push_back(v);
    }
    compute_bounds(mesh);
    EXPECT_EQ(mesh.bounds.min, glm::vec3(-1, -5, 3));
    EXPECT_EQ(mesh.bounds.max, glm::vec3(4, 2, 6));
    EXPECT_EQ(mesh.bounds.center(), glm::vec3(1.5f, -1.5f, 4.5f));

    // close_set() turns the indices added since the last set into a set; the lecture's view is derived.
    mesh.indices.assign(78 * 3, 0);
    mesh.close_set(2);
    mesh.close_set(4);  // nothing added: no empty set
    mesh.indices.resize(5152 * 3);
    mesh.close_set(5);
    mesh.indices.resize(11602 * 3);
    mesh.close_set(3);
    ASSERT_EQ(mesh.sets.size(), 3u);
    EXPECT_EQ(mesh.sets[0].first_triangle(), 0u);
    EXPECT_EQ(mesh.sets[0].triangle_count(), 78u);
    EXPECT_EQ(mesh.sets[0].material, 2u);
    EXPECT_EQ(mesh.sets[1].first_triangle(), 78u);
    EXPECT_EQ(mesh.sets[1].first_index, 234u);
    EXPECT_EQ(mesh.sets[1].triangle_count(), 5074u);
    EXPECT_EQ(mesh.sets[2].material, 3u);
    EXPECT_EQ(mesh.sets[2].upper_limit(), 11602u);
}

TEST(MeshMath, TangentsDoNotDependOnTheThreadCount) {
    MeshData mesh;
    const int n = 550;  // 605,000 triangles: enough for three threads (600,000 indices each)
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            Vertex v;
            // Irregular values: sums of them depend on the order of the terms.
            v.position = {float(i) + 0.3f * std::sin(float(i * j)), float(j) + 0.2f * std::cos(float(i + 3 * j)),
                          std::sin(float(i) * 0.1f) * std::cos(float(j) * 0.2f)};
            v.uv = {(float(i) + 0.1f * std::cos(float(i * i + j))) / n, float(j * j) / float(n * n)};
            mesh.vertices.push_back(v);
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = std::uint32_t(j * (n + 1) + i), b = a + 1, c = a + std::uint32_t(n) + 2,
                                d = a + std::uint32_t(n) + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    compute_normals(mesh);
    // The same triangles, the even ones first and then the odd ones backwards: nearly every vertex is then shared by
    // the triangle ranges that the threads take, and what the later ranges add to it must still come in index order.
    MeshData interleaved = mesh;
    const std::size_t triangles = mesh.indices.size() / 3, half = (triangles + 1) / 2;
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::size_t from = t < half ? 2 * t : 2 * (triangles - 1 - t) + 1;
        for (int k = 0; k < 3; ++k)
            interleaved.indices[3 * t + std::size_t(k)] = mesh.indices[3 * from + std::size_t(k)];
    }
    for (MeshData* input : {&mesh, &interleaved}) {
        MeshData one = *input;
        compute_tangents(one, 1);
        for (int threads : {2, 3}) {
            MeshData more = *input;
            compute_tangents(more, threads);
            for (std::size_t i = 0; i < one.vertices.size(); ++i) {
                ASSERT_EQ(one.vertices[i].tangent, more.vertices[i].tangent) << i << ", " << threads << " threads";
                EXPECT_NEAR(glm::dot(glm::vec3(one.vertices[i].tangent), one.vertices[i].normal), 0.0f, 1e-5f);
            }
        }
    }
}

}  // namespace
}  // namespace lucerna
