#include <gtest/gtest.h>

#include <cmath>

#include "foldvr/core/metrics/distortion_metrics.h"
#include "mesh_builders.h"

using namespace foldvr;

namespace {
const glm::dvec3 A(0, 0, 0), B(2, 0, 0), C(0.5, 1.5, 0.3);
}

TEST(DistortionMetrics, RigidMotionIsOne) {
    const double c = std::cos(0.8), s = std::sin(0.8);
    auto rigid = [&](glm::dvec3 p) { return glm::dvec3(c * p.x - s * p.z + 3.0, p.y - 1.0, s * p.x + c * p.z + 2.0); };
    EXPECT_NEAR(sorkineDistortion(A, B, C, rigid(A), rigid(B), rigid(C)), 1.0, 1e-12);
}

TEST(DistortionMetrics, UniformScalingAndCompressionScoreAlike) {
    EXPECT_NEAR(sorkineDistortion(A, B, C, 2.0 * A, 2.0 * B, 2.0 * C), 2.0, 1e-12);
    EXPECT_NEAR(sorkineDistortion(A, B, C, 0.5 * A, 0.5 * B, 0.5 * C), 2.0, 1e-12);  // 1 / sigma_min
}

TEST(DistortionMetrics, StretchAlongOneAxis) {
    // A triangle in the XZ plane stretched by 3 along x: singular values 3 and 1.
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 0, 1);
    EXPECT_NEAR(sorkineDistortion(a, b, c, a, glm::dvec3(3, 0, 0), c), 3.0, 1e-12);
    // ... and squeezed to a third: 1 / sigma_min = 3.
    EXPECT_NEAR(sorkineDistortion(a, b, c, a, glm::dvec3(1.0 / 3.0, 0, 0), c), 3.0, 1e-12);
}

TEST(DistortionMetrics, DegenerateImagesAreInfinite) {
    EXPECT_TRUE(std::isinf(sorkineDistortion(A, B, C, A, A, A)));
}

TEST(DistortionMetrics, NavMeshUnderIdentityAndHalving) {
    const NavMesh m = test::grid(3, 2);
    std::vector<glm::dvec2> same, half;
    for (size_t v = 0; v < m.vertexCount(); ++v) same.push_back(m.vertex(int(v))), half.push_back(0.5 * m.vertex(int(v)));
    const DistortionStatistics identity = navMeshDistortion(m, same);
    EXPECT_EQ(identity.triangles, 12u);
    EXPECT_NEAR(identity.average, 1.0, 1e-12);
    EXPECT_NEAR(identity.maximum, 1.0, 1e-12);
    const DistortionStatistics halved = navMeshDistortion(m, half);
    EXPECT_NEAR(halved.average, 2.0, 1e-12);
}

TEST(DistortionMetrics, ShearGivesItsLargestSingularValue) {
    // [[1, 1], [0, 1]] on a triangle of the XZ plane: x' = x + z; sigma = (1 +- sqrt 5) / 2 in absolute value.
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 0, 1);
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    EXPECT_NEAR(sorkineDistortion(a, b, c, a, b, glm::dvec3(1, 0, 1)), phi, 1e-12);
}

TEST(DistortionMetrics, IdentityIsOne) {
    EXPECT_NEAR(sorkineDistortion(A, B, C, A, B, C), 1.0, 1e-12);
}

TEST(DistortionMetrics, MedianOfOddEvenAndNoValues) {
    EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
    EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
    EXPECT_EQ(median({1.0, 1000.0, 1.0}), 1.0);  // one outlier moves the mean to 334, not the median
    EXPECT_EQ(median({}), 0.0);
}

TEST(DistortionMetrics, StretchIgnoresSizeAndScoresShape) {
    // A similarity (rotation, uniform scale by 3, translation) keeps the shape: stretch 1, where Sorkine's measure is 3.
    const double c = std::cos(0.4), s = std::sin(0.4);
    auto similar = [&](glm::dvec3 p) { return 3.0 * glm::dvec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z) + glm::dvec3(1, 2, 3); };
    EXPECT_NEAR(stretchDistortion(A, B, C, similar(A), similar(B), similar(C)), 1.0, 1e-12);
    EXPECT_NEAR(sorkineDistortion(A, B, C, similar(A), similar(B), similar(C)), 3.0, 1e-12);
    // Stretched by 3 along x: sigma 3 and 1, so 3; the shear [[1, 1], [0, 1]]: phi / (1 / phi) = phi^2.
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), d(0, 0, 1);
    EXPECT_NEAR(stretchDistortion(a, b, d, a, glm::dvec3(3, 0, 0), d), 3.0, 1e-12);
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    EXPECT_NEAR(stretchDistortion(a, b, d, a, b, glm::dvec3(1, 0, 1)), phi * phi, 1e-12);
    EXPECT_TRUE(std::isinf(stretchDistortion(A, B, C, A, A, A)));
}
