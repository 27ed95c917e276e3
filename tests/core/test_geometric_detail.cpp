#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "foldvr/core/features/geometric_detail.h"

using namespace foldvr;

namespace {

// A w x d grid of unit squares in the plane y = 0 (shared vertices).
Scene flatGrid(int w, int d) {
    Scene s;
    for (int z = 0; z <= d; ++z)
        for (int x = 0; x <= w; ++x) s.vertices.push_back({{float(x), 0.0f, float(z)}, {0, 1, 0}, {0, 0}});
    for (int z = 0; z < d; ++z)
        for (int x = 0; x < w; ++x) {
            const std::uint32_t a = z * (w + 1) + x, b = a + 1, c = a + w + 1, e = c + 1;
            s.indices.insert(s.indices.end(), {a, c, b, b, c, e});
        }
    s.ranges.push_back({0, std::uint32_t(s.indices.size()), -1, false});
    return s;
}

// An axis-aligned box with its vertices split per face (as exporters write hard edges), plus a flat floor with
// many vertices so that the percentile is not taken over the box alone.
Scene boxWithSplitVertices() {
    Scene s;
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : axes) {
        const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(n, u);
        const std::uint32_t base = std::uint32_t(s.vertices.size());
        for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
            s.vertices.push_back({n + float(a) * u + float(b) * v + glm::vec3(0, 5, 0), n, {0, 0}});
        s.indices.insert(s.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    s.ranges.push_back({0, std::uint32_t(s.indices.size()), -1, false});
    return s;
}

}  // namespace

TEST(GeometricDetail, IsZeroOnAPlane) {
    const GeometricDetail g = computeGeometricDetail(flatGrid(6, 4));
    ASSERT_EQ(g.perVertex.size(), 35u);
    for (float v : g.perVertex) EXPECT_EQ(v, 0.0f);
    EXPECT_EQ(g.normaliser, 0.0);
}

TEST(GeometricDetail, IsHighAlongTheCreasesOfABoxWithSplitVertices) {
    const Scene box = boxWithSplitVertices();
    const GeometricDetail g = computeGeometricDetail(box);
    EXPECT_EQ(g.weldedVertices, 8u);  // 24 split vertices weld into the 8 corners
    // Every corner of a box lies on three creases: all vertices rank high (the triangulation makes the
    // area-weighted normals differ a little from corner to corner).
    for (float v : g.perVertex) EXPECT_GT(v, 0.5f);
    EXPECT_GT(g.normaliser, 0.5);
}

TEST(GeometricDetail, CreaseVerticesStandOutFromFlatOnes) {
    // A folded sheet: a flat grid whose last column is bent up by 90 degrees.
    Scene s = flatGrid(6, 3);
    for (SceneVertex& v : s.vertices)
        if (v.position.x > 5.5f) v.position = glm::vec3(5.0f, 1.0f, v.position.z);
    const GeometricDetail g = computeGeometricDetail(s);
    for (size_t i = 0; i < s.vertices.size(); ++i) {
        const float x = s.vertices[i].position.x, y = s.vertices[i].position.y;
        if (x < 3.5f) EXPECT_EQ(g.perVertex[i], 0.0f) << i;
        if (x > 4.5f && y < 0.5f) EXPECT_GT(g.perVertex[i], 0.5f) << i;  // on the crease
    }
}

TEST(GeometricDetail, DuplicatedReversedFacesDoNotBreakIt) {
    Scene s = boxWithSplitVertices();
    const size_t n = s.indices.size();
    for (size_t t = 0; t < n; t += 3) s.indices.insert(s.indices.end(), {s.indices[t], s.indices[t + 2], s.indices[t + 1]});
    s.ranges[0].indexCount = std::uint32_t(s.indices.size());
    const GeometricDetail g = computeGeometricDetail(s);
    EXPECT_GT(g.facesOutsideManifold, 0u);
    for (float v : g.perVertex) EXPECT_GT(v, 0.5f);
}
