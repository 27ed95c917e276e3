// delta_g (scene_distortion.h): known answers for affine maps of scene triangles, the Step 2 map of an identity and
// a rigid folding, the feature density per triangle and the top-50 % statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "foldvr/core/metrics/scene_distortion.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

// A floor triangle, a wall triangle and a sloped one.
Scene threeTriangles() {
    Scene s;
    const glm::vec3 corners[9] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {3, 0, 0}, {0, 0, 2}, {0.5f, 1, 3}, {1, 0.3f, 2}};
    for (const glm::vec3& p : corners) {
        s.indices.push_back(std::uint32_t(s.vertices.size()));
        s.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(0)});
    }
    s.ranges = {{0, 9, -1, false}};
    return s;
}

std::vector<double> under(const Scene& s, glm::dmat2 linear, glm::dvec2 shift = glm::dvec2(0.0), double maxEdge = 0.0) {
    return triangleDistortions(s, pointMap([&](glm::dvec2 p) { return linear * p + shift; }), maxEdge);
}

TEST(SceneDistortion, IdentityAndRigidMotionGiveOne) {
    const Scene s = threeTriangles();
    for (const double d : under(s, glm::dmat2(1.0))) EXPECT_NEAR(d, 1.0, 1e-6);
    const double c = std::cos(1.1), n = std::sin(1.1);
    for (const double d : under(s, glm::dmat2(c, n, -n, c), {4.0, -2.0})) EXPECT_NEAR(d, 1.0, 1e-6);
}

TEST(SceneDistortion, UniformScaleByTwoOrByAHalfGivesTwoOnTheFloor) {
    const Scene s = threeTriangles();
    EXPECT_NEAR(under(s, glm::dmat2(2.0))[0], 2.0, 1e-6);
    EXPECT_NEAR(under(s, glm::dmat2(0.5))[0], 2.0, 1e-6);
    // Cutting into pieces changes nothing for an affine map.
    for (const double d : under(s, glm::dmat2(0.5), glm::dvec2(0.0), 0.1)) EXPECT_NEAR(d, 2.0, 1e-6);
}

TEST(SceneDistortion, PiecesFollowANonAffineMap) {
    // x' = x^2 / 2 + x on the floor triangle (0,0)-(0,1)-(1,0) [x, z]: dx'/dx = 1 + x, so the pieces see stretches
    // from 1 to 2 in x (and 1 in z). Whole: the corners' affine map stretches x by 1.5. Pieces: their mean, also 1.5
    // to first order, but the maximum over the triangle is found only by the pieces.
    Scene s = threeTriangles();
    const TriangleMapFunction bend = pointMap([](glm::dvec2 p) { return glm::dvec2(p.x + 0.5 * p.x * p.x, p.y); });
    const double whole = triangleDistortions(s, bend)[0];
    EXPECT_NEAR(whole, 1.5, 1e-9);
    const double pieces = triangleDistortions(s, bend, 0.05)[0];
    // Mean of (1 + x) over the triangle's area: 1 + 1/3 (the centroid's x), to within the pieces' size.
    EXPECT_NEAR(pieces, 1.0 + 1.0 / 3.0, 0.02);
}

TEST(SceneDistortion, ShearGivesTheGoldenRatioOnTheFloor) {
    // [[1, 1], [0, 1]]: x' = x + z. Singular values (1 +- sqrt 5) / 2 in absolute value: max(phi, 1 / (1 / phi)).
    const Scene s = threeTriangles();
    const glm::dmat2 shear(glm::dvec2(1, 0), glm::dvec2(1, 1));  // columns
    EXPECT_NEAR(under(s, shear)[0], (1.0 + std::sqrt(5.0)) / 2.0, 1e-6);
}

TEST(SceneDistortion, WallsKeepTheirHeightSoAHorizontalScaleStretchesOneWay) {
    // The wall triangle (in the plane z = 0) under x -> 2x: singular values 2 and 1.
    const Scene s = threeTriangles();
    EXPECT_NEAR(under(s, glm::dmat2(glm::dvec2(2, 0), glm::dvec2(0, 1)))[1], 2.0, 1e-6);
}

TEST(SceneDistortion, BezierMapOfIdentityFoldingIsOneEverywhere) {
    const NavMesh m = test::lShape();
    std::vector<glm::dvec2> vertices, midpoints;
    for (size_t v = 0; v < m.vertexCount(); ++v) vertices.push_back(m.vertex(int(v)));
    for (const InteriorEdge& e : m.interiorEdges()) midpoints.push_back(0.5 * (m.vertex(e.v0) + m.vertex(e.v1)));
    const BezierMap map(m.quadMesh(), vertices, midpoints);
    const Scene s = threeTriangles();
    for (const double d : triangleDistortions(s, bezierTriangleMap(map), 0.3)) EXPECT_NEAR(d, 1.0, 1e-6);
}

TEST(SceneDistortion, TopHalfStatisticsUseTheMedianKey) {
    const std::vector<double> values{1.0, 2.0, 3.0, 10.0, INFINITY};
    const std::vector<double> key{0.0, 0.1, 0.5, 0.9, 0.2};
    const DistortionStatistics all = distortionStatistics(values);
    EXPECT_EQ(all.triangles, 5u);
    EXPECT_EQ(all.degenerate, 1u);
    EXPECT_DOUBLE_EQ(all.average, 4.0);
    EXPECT_DOUBLE_EQ(all.maximum, 10.0);
    // Median key 0.2: entries with keys 0.2, 0.5, 0.9 -> values inf (degenerate), 3, 10.
    const DistortionStatistics top = statisticsOfTopHalf(values, key);
    EXPECT_EQ(top.triangles, 3u);
    EXPECT_EQ(top.degenerate, 1u);
    EXPECT_DOUBLE_EQ(top.average, 6.5);
    EXPECT_DOUBLE_EQ(top.maximum, 10.0);
}

TEST(SceneDistortion, FeatureDensityIsTheMeanOverEachTrianglesTexels) {
    const Scene s = threeTriangles();
    RecordingContext context;
    const Atlas atlas = buildAtlas(s, AtlasOptions{}, context);
    std::vector<float> f(atlas.texelTriangle.size(), 0.0f);
    for (size_t i = 0; i < f.size(); ++i)
        if (atlas.texelTriangle[i] >= 0) f[i] = float(atlas.texelTriangle[i] + 1);  // triangle t has f = t + 1
    const std::vector<double> density = triangleFeatureDensity(atlas, f, s.triangleCount());
    ASSERT_EQ(density.size(), 3u);
    for (size_t t = 0; t < 3; ++t) EXPECT_DOUBLE_EQ(density[t], double(t + 1));
}

}  // namespace
}  // namespace foldvr
