#include <gtest/gtest.h>

#include "foldvr/core/scene/camera.h"

using namespace foldvr;

namespace {
glm::dvec3 toView(const ViewTransform& t, glm::dvec3 p) { return glm::dvec3(t.view * glm::dvec4(p, 1.0)); }
}  // namespace

TEST(Camera, YawZeroLooksAlongMinusZAndNinetyAlongMinusX) {
    PerspectiveCamera c;
    c.eye = {1, 2, 3};
    EXPECT_NEAR(c.forward().z, -1.0, 1e-12);
    const glm::dvec3 ahead = toView(c.transform(1.0), c.eye + glm::dvec3(0, 0, -5));
    EXPECT_NEAR(ahead.z, -5.0, 1e-9);
    EXPECT_NEAR(ahead.x, 0.0, 1e-9);
    c.yawDegrees = 90;
    EXPECT_NEAR(c.forward().x, -1.0, 1e-12);
    const glm::dvec3 left = toView(c.transform(1.0), c.eye + glm::dvec3(-5, 0, 0));
    EXPECT_NEAR(left.z, -5.0, 1e-9);
}

TEST(Camera, PitchUpLooksUp) {
    PerspectiveCamera c;
    c.pitchDegrees = 90;
    EXPECT_NEAR(c.forward().y, 1.0, 1e-12);
    const glm::dvec3 above = toView(c.transform(1.0), glm::dvec3(0, 3, 0));
    EXPECT_NEAR(above.z, -3.0, 1e-9);
}

TEST(Camera, TopViewPutsPlusXRightAndPlusZDown) {
    TopViewCamera top;
    top.centre = {0, 0};
    top.size = {10, 10};
    const ViewTransform t = top.transform();
    const glm::dvec4 clipX = t.projection * t.view * glm::dvec4(4, 0, 0, 1);
    const glm::dvec4 clipZ = t.projection * t.view * glm::dvec4(0, 0, 4, 1);
    EXPECT_GT(clipX.x, 0.5);  // right
    EXPECT_LT(clipZ.y, -0.5); // down
}

TEST(Camera, CubeFacesLookAlongTheAxes) {
    const auto faces = cubeMapFaces({0, 0, 0}, 0.1, 100);
    const glm::dvec3 axis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const glm::dvec3 v = toView(faces[f], axis[f] * 2.0);
        EXPECT_NEAR(v.z, -2.0, 1e-9) << f;
        EXPECT_NEAR(v.x, 0.0, 1e-9) << f;
    }
}
