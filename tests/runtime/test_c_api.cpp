// The C API on packages with known answers: a rigid folding maps, tracks and refines as that motion; errors come
// back as statuses with messages; a package is read from many threads at once.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "foldvr/runtime/package.h"
#include "foldvr_runtime.h"
#include "runtime/package_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

using test::RigidMotion;

const RigidMotion kMotion{0.7, {0.5, -1.25}};

struct OpenPackage {
    foldvr_package* package = nullptr;
    explicit OpenPackage(const Package& p, const std::string& name = "rigid.fvrpkg") {
        const auto path = test::scratchDir() / name;
        test::writeFile(path, encodePackage(p));
        EXPECT_EQ(foldvr_package_open(path.c_str(), &package), FOLDVR_OK) << foldvr_last_error();
    }
    ~OpenPackage() { foldvr_package_close(package); }
};

TEST(RuntimeCApi, RigidFoldingMapsPointsAndVerticesRigidly) {
    const OpenPackage open(test::rigidPackage(4, 3, kMotion));
    ASSERT_NE(open.package, nullptr);
    EXPECT_EQ(foldvr_package_quad_count(open.package), 12u);
    EXPECT_STREQ(foldvr_package_scene_fingerprint(open.package), "0123456789abcdef");
    for (const glm::dvec2 p : {glm::dvec2(0.3, 0.4), glm::dvec2(3.9, 2.2), glm::dvec2(-0.5, 1.0) /* outside M */}) {
        const float in[2] = {float(p.x), float(p.y)};
        float out[2];
        ASSERT_EQ(foldvr_map_point(open.package, in, out), FOLDVR_OK);
        const glm::dvec2 expected = kMotion(glm::dvec2(in[0], in[1]));
        EXPECT_NEAR(out[0], expected.x, 1e-5);
        EXPECT_NEAR(out[1], expected.y, 1e-5);
    }
    const float xyz[6] = {1.2f, 0.7f, 2.1f, 3.3f, -1.0f, 0.6f};
    float mapped[6];
    ASSERT_EQ(foldvr_map_points(open.package, xyz, 2, mapped), FOLDVR_OK);
    EXPECT_EQ(mapped[1], 0.7f);  // heights kept
    EXPECT_EQ(mapped[4], -1.0f);
    EXPECT_NEAR(mapped[3], kMotion({3.3f, 0.6f}).x, 1e-5);
}

TEST(RuntimeCApi, RefinementOfARigidFoldingIsThatMotion) {
    // W is the rigid map taking p_max to p'_max with J's rotation: for a rigid folding it is the folding itself,
    // so every vertex lands at its rigid image wherever the density is.
    const OpenPackage open(test::rigidPackage(4, 3, kMotion));
    foldvr_feature_window* window = nullptr;
    ASSERT_EQ(foldvr_feature_window_create(open.package, &window), FOLDVR_OK);
    const float user[2] = {2.0f, 1.5f};
    ASSERT_EQ(foldvr_feature_window_update(window, user, 2.0f), FOLDVR_OK);
    foldvr_feature_window_info info;
    ASSERT_EQ(foldvr_feature_window_get(window, &info), FOLDVR_OK);
    EXPECT_GT(info.width, 0);
    EXPECT_NEAR(info.texel_size, 0.1f, 1e-7);
    const float vertices[9] = {2.5f, 0.0f, 1.5f, 3.2f, 1.0f, 0.4f, 0.9f, 2.0f, 2.9f};
    foldvr_vertex_attributes attributes[3];
    ASSERT_EQ(foldvr_prepare_vertices(open.package, vertices, 3, 5, attributes), FOLDVR_OK);
    const double c = std::cos(kMotion.angle), s = std::sin(kMotion.angle);
    for (int i = 0; i < 3; ++i) {
        const glm::dvec2 expected = kMotion({vertices[3 * i], vertices[3 * i + 2]});
        EXPECT_NEAR(attributes[i].mapped[0], expected.x, 1e-5);
        EXPECT_NEAR(attributes[i].jacobian[0], c, 1e-5);  // column-major: J = R
        EXPECT_NEAR(attributes[i].jacobian[1], s, 1e-5);
        EXPECT_NEAR(attributes[i].jacobian[2], -s, 1e-5);
        float out[3];
        ASSERT_EQ(foldvr_redirect_vertex(open.package, window, &vertices[3 * i], &attributes[i], out), FOLDVR_OK);
        EXPECT_NEAR(out[0], expected.x, 1e-4);
        EXPECT_EQ(out[1], vertices[3 * i + 1]);
        EXPECT_NEAR(out[2], expected.y, 1e-4);
    }
    foldvr_feature_window_destroy(window);
}

TEST(RuntimeCApi, TheFogReadsTheDistanceAlongMFromThePackage) {
    Package p = test::rigidPackage(4, 3, kMotion);
    p.info.render.geodesicRadius = 3.0;
    p.info.render.fogDistance = 1.0;
    p.info.render.fogGrey = 0.4;
    const OpenPackage open(p);
    foldvr_render_parameters r;
    ASSERT_EQ(foldvr_package_render_parameters(open.package, &r), FOLDVR_OK);
    EXPECT_FLOAT_EQ(r.fog_grey, 0.4f);
    EXPECT_EQ(r.occlusion_along_mesh, 1);  // the defaults (RenderParameters)
    EXPECT_EQ(r.shown_faces_only, 1);
    EXPECT_LT(r.fog_end, 3.0f);  // inside the radius: what it cuts has faded
    EXPECT_NEAR(r.fog_end - r.fog_start, 1.0f, 1e-6);
    // The user at the centre of quad 0 of the 4 x 3 grid of unit quads.
    const float user[2] = {0.5f, 0.5f};
    ASSERT_EQ(foldvr_fog_corner_distances(open.package, 0, user, nullptr, 0), 12u);
    std::vector<float> corners(4 * 12);
    ASSERT_EQ(foldvr_fog_corner_distances(open.package, 0, user, corners.data(), 12), 12u);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(corners[size_t(k)], std::sqrt(0.5f), 1e-5);  // quad 0's own corners
    for (float d : corners) EXPECT_LE(d, r.fog_end);                                      // capped
    // A vertex of quad 5 (x and z in [1, 2]): its bilinear distance is the straight one within the 8 % of paths
    // along edges and diagonals, plus the bilinear error over one quad.
    const float vertex[3] = {1.25f, 0.0f, 1.75f};
    foldvr_vertex_attributes a;
    ASSERT_EQ(foldvr_prepare_vertices(open.package, vertex, 1, 5, &a), FOLDVR_OK);
    const float* c = &corners[4 * 5];
    const float bottom = c[0] + (c[1] - c[0]) * a.home_st[0], top = c[3] + (c[2] - c[3]) * a.home_st[0];
    const float along = bottom + (top - bottom) * a.home_st[1];
    EXPECT_NEAR(along, std::hypot(0.75f, 1.25f), 0.2f) << "s, t = " << a.home_st[0] << ", " << a.home_st[1];
    EXPECT_EQ(foldvr_fog_corner_distances(open.package, 99, user, corners.data(), 12), 0u);
    EXPECT_NE(std::string(foldvr_last_error()).find("no such quad"), std::string::npos);
}

TEST(RuntimeCApi, TrackingInvertsTheFoldingAndTurnsTheHeadingBack) {
    const OpenPackage open(test::rigidPackage(4, 3, kMotion));
    foldvr_tracker* tracker = nullptr;
    ASSERT_EQ(foldvr_tracker_create(open.package, 0, &tracker), FOLDVR_OK);
    // Walk the virtual row z = 0.5 physically, from quad 0 to the last column.
    for (double x = 0.2; x < 3.9; x += 0.25) {
        const glm::dvec2 physical = kMotion({x, 0.5});
        const float at[2] = {float(physical.x), float(physical.y)};
        foldvr_tracked_pose pose;
        ASSERT_EQ(foldvr_tracker_update(tracker, at, 30.0f, &pose), FOLDVR_OK);
        EXPECT_EQ(pose.on_mesh, 1);
        EXPECT_EQ(pose.quad, int(x));  // row 0: quad index = column
        EXPECT_NEAR(pose.virtual_xz[0], x, 1e-4);
        EXPECT_NEAR(pose.virtual_xz[1], 0.5, 1e-4);
        // The folding turns headings by 0.7 rad from x toward z: clockwise seen from above, a yaw of -40.1 degrees.
        // The virtual heading is the physical one turned back.
        EXPECT_NEAR(pose.virtual_yaw_degrees, 30.0 + kMotion.angle * 180.0 / M_PI, 1e-3);
    }
    foldvr_tracker_destroy(tracker);
}

TEST(RuntimeCApi, TheRigidViewOfARigidFoldingLooksAlongTheVirtualHeading) {
    Package rigid = test::rigidPackage(4, 3, kMotion);
    rigid.info.render.rigidView = false;
    EXPECT_EQ(foldvr_package_rigid_view(OpenPackage(rigid, "mapped.fvrpkg").package), 0);
    rigid.info.render.rigidView = true;
    const OpenPackage open(rigid);
    EXPECT_EQ(foldvr_package_rigid_view(open.package), 1);
    const float at[2] = {2.3f, 1.4f};
    float yaw = 0.0f;
    ASSERT_EQ(foldvr_rigid_view_yaw(open.package, 6, at, 30.0f, &yaw), FOLDVR_OK) << foldvr_last_error();
    EXPECT_NEAR(yaw, 30.0 + kMotion.angle * 180.0 / M_PI, 1e-3);  // the heading turned back, as the tracker's
    EXPECT_EQ(foldvr_rigid_view_yaw(open.package, 12, at, 30.0f, &yaw), FOLDVR_ERROR_ARGUMENT);
    EXPECT_NE(std::string(foldvr_last_error()).find("no such quad"), std::string::npos);
    EXPECT_EQ(foldvr_rigid_view_yaw(open.package, 6, at, NAN, &yaw), FOLDVR_ERROR_ARGUMENT);
    EXPECT_EQ(foldvr_rigid_view_yaw(open.package, 6, at, 30.0f, nullptr), FOLDVR_ERROR_ARGUMENT);

    // The tracker's view yaw, before and after walking: on a rigid folding every direction turns alike.
    foldvr_tracker* tracker = nullptr;
    ASSERT_EQ(foldvr_tracker_create(open.package, 0, &tracker), FOLDVR_OK) << foldvr_last_error();
    for (double x = 0.5; x < 3.5; x += 0.25) {
        const glm::dvec2 physical = kMotion(glm::dvec2(x, 1.5));
        const float p[2] = {float(physical.x), float(physical.y)};
        foldvr_tracked_pose pose;
        ASSERT_EQ(foldvr_tracker_update(tracker, p, 30.0f, &pose), FOLDVR_OK);
        ASSERT_EQ(foldvr_tracker_view_yaw(tracker, 30.0f, &yaw), FOLDVR_OK) << foldvr_last_error();
        EXPECT_NEAR(yaw, 30.0 + kMotion.angle * 180.0 / M_PI, 1e-3) << "at x = " << x;
    }
    EXPECT_EQ(foldvr_tracker_view_yaw(tracker, NAN, &yaw), FOLDVR_ERROR_ARGUMENT);
    EXPECT_EQ(foldvr_tracker_view_yaw(tracker, 30.0f, nullptr), FOLDVR_ERROR_ARGUMENT);
    EXPECT_EQ(foldvr_tracker_view_yaw(nullptr, 30.0f, &yaw), FOLDVR_ERROR_ARGUMENT);
    foldvr_tracker_destroy(tracker);
}

// A strip sheared across its walk, (x, z) -> (x, z + 0.6 x): walking along its image, the tracker's view yaw looks
// along the strip (the virtual walking direction); the yaw without the walk is turned off it by the shear.
TEST(RuntimeCApi, TheTrackersViewYawLooksWhereTheVisitorWalks) {
    Package sheared = test::rigidPackage(12, 2, {});
    const test::Folded folded = test::foldedBy(sheared.mesh, [](glm::dvec2 p) { return glm::dvec2(p.x, p.y + 0.6 * p.x); });
    sheared.foldedVertices = folded.vertices;
    sheared.foldedMidpoints = folded.midpoints;
    sheared.info.render.rigidView = true;
    const OpenPackage open(sheared, "sheared.fvrpkg");
    foldvr_tracker* tracker = nullptr;
    ASSERT_EQ(foldvr_tracker_create(open.package, 3, &tracker), FOLDVR_OK) << foldvr_last_error();
    const double physicalYaw = std::atan2(-1.0, -0.6) * 180.0 / M_PI;  // heading (1, 0.6): yaw 0 looks along -z
    const double alongStrip = std::atan2(-1.0, -0.0) * 180.0 / M_PI;   // heading (1, 0)
    for (double x = 3.0; x <= 8.0; x += 0.05) {
        const float p[2] = {float(x), float(1.0 + 0.6 * x)};
        foldvr_tracked_pose pose;
        ASSERT_EQ(foldvr_tracker_update(tracker, p, float(physicalYaw), &pose), FOLDVR_OK);
        if (x < 4.0) continue;  // a metre walked: the direction is the walk's
        float walking = 0.0f, still = 0.0f;
        ASSERT_EQ(foldvr_tracker_view_yaw(tracker, float(physicalYaw), &walking), FOLDVR_OK) << foldvr_last_error();
        ASSERT_EQ(foldvr_rigid_view_yaw(open.package, pose.quad, pose.virtual_xz, float(physicalYaw), &still), FOLDVR_OK);
        EXPECT_NEAR(std::remainder(walking - alongStrip, 360.0), 0.0, 0.5) << "at x = " << x;
        EXPECT_GT(std::abs(std::remainder(still - alongStrip, 360.0)), 10.0) << "at x = " << x;
    }
    foldvr_tracker_destroy(tracker);
}

TEST(RuntimeCApi, TrianglesNearAreThoseHomedInQuadsWithinTheRadius) {
    Package p = test::rigidPackage(12, 1, {}, 24);  // 12 quads in a row, triangle t homed in quad t % 12
    p.info.render.geodesicRadius = 2.0;
    const OpenPackage open(p, "row.fvrpkg");
    const float user[2] = {0.5f, 0.5f};
    const size_t n = foldvr_triangles_near(open.package, 0, user, nullptr, 0);
    std::vector<uint32_t> triangles(n);
    ASSERT_EQ(foldvr_triangles_near(open.package, 0, user, triangles.data(), n), n);
    // Quads 0, 1, 2 have centroids within 2 m along the row: triangles 0-2 and 12-14.
    EXPECT_EQ(triangles, (std::vector<uint32_t>{0, 1, 2, 12, 13, 14}));
}

TEST(RuntimeCApi, ATriangleWithAChoiceOfHomesIsDrawnFromTheOneNearestTheUserAlongM) {
    Package p = test::rigidPackage(12, 1, {}, 24);
    p.info.render.geodesicRadius = 2.0;
    // Triangle 5 (home quad 5, 5 m from the user in quad 0: not drawn) may also be drawn from quad 1, 2 m off it.
    p.homeChoices.copy = {5, 5};
    p.homeChoices.home = {5, 1};
    p.homeChoices.offMesh = {0.0f, 2.0f};
    p.homeChoices.start = {0, 2};
    const OpenPackage open(p, "row.fvrpkg");
    int32_t homes[8] = {};
    ASSERT_EQ(foldvr_triangle_homes(open.package, 5, homes, 8), 2u);
    EXPECT_EQ(homes[0], 5);
    EXPECT_EQ(homes[1], 1);
    ASSERT_EQ(foldvr_triangle_homes(open.package, 4, homes, 8), 1u);
    EXPECT_EQ(homes[0], 4);
    const auto drawn = [&](float x) {
        const float user[2] = {x, 0.5f};
        const int quad = int(x);
        std::vector<uint32_t> triangles(24);
        std::vector<int32_t> from(24);
        const size_t n = foldvr_triangles_near_with_homes(open.package, quad, user, triangles.data(), from.data(), 24);
        std::vector<std::pair<uint32_t, int32_t>> out;
        for (size_t i = 0; i < n; ++i) out.push_back({triangles[i], from[i]});
        return out;
    };
    // In quad 0: quad 1 is 0.5 m along M + 2 m off, quad 5 is 4.5 m: drawn from quad 1, beside triangles 0-2, 12-14.
    EXPECT_EQ(drawn(0.5f), (std::vector<std::pair<uint32_t, int32_t>>{{0, 0}, {1, 1}, {2, 2}, {5, 1}, {12, 0}, {13, 1}, {14, 2}}));
    // In quad 5: its own home (0 m) beats quad 1 (out of reach).
    const auto at5 = drawn(5.5f);
    EXPECT_NE(std::find(at5.begin(), at5.end(), std::pair<uint32_t, int32_t>{5, 5}), at5.end());
    EXPECT_EQ(std::find(at5.begin(), at5.end(), std::pair<uint32_t, int32_t>{5, 1}), at5.end());
    // foldvr_triangles_near lists the same triangles.
    const float user[2] = {0.5f, 0.5f};
    std::vector<uint32_t> triangles(24);
    triangles.resize(foldvr_triangles_near(open.package, 0, user, triangles.data(), 24));
    EXPECT_EQ(triangles, (std::vector<uint32_t>{0, 1, 2, 5, 12, 13, 14}));
}

TEST(RuntimeCApi, ErrorsAreStatusesWithMessages) {
    foldvr_package* package = reinterpret_cast<foldvr_package*>(1);
    EXPECT_EQ(foldvr_package_open("/nonexistent/p.fvrpkg", &package), FOLDVR_ERROR_INPUT);
    EXPECT_EQ(package, nullptr);
    EXPECT_NE(std::string(foldvr_last_error()).find("/nonexistent/p.fvrpkg"), std::string::npos);
    const auto truncated = test::scratchDir() / "truncated.fvrpkg";
    const std::string bytes = encodePackage(test::rigidPackage(2, 2, {}));
    test::writeFile(truncated, bytes.substr(0, bytes.size() / 2));
    EXPECT_EQ(foldvr_package_open(truncated.c_str(), &package), FOLDVR_ERROR_INPUT);
    EXPECT_NE(std::string(foldvr_last_error()).find("truncated"), std::string::npos) << foldvr_last_error();
    EXPECT_EQ(foldvr_package_open(nullptr, &package), FOLDVR_ERROR_ARGUMENT);
    const OpenPackage open(test::rigidPackage(2, 2, {}));
    foldvr_tracker* tracker = nullptr;
    EXPECT_EQ(foldvr_tracker_create(open.package, 99, &tracker), FOLDVR_ERROR_ARGUMENT);
    EXPECT_NE(std::string(foldvr_last_error()).find("no quad 99"), std::string::npos);
    const float nan[2] = {std::nanf(""), 0.0f};
    ASSERT_EQ(foldvr_tracker_create(open.package, 0, &tracker), FOLDVR_OK);
    foldvr_tracked_pose pose;
    EXPECT_EQ(foldvr_tracker_update(tracker, nan, 0.0f, &pose), FOLDVR_ERROR_ARGUMENT);
    foldvr_tracker_destroy(tracker);
    EXPECT_EQ(foldvr_map_point(nullptr, nan, nullptr), FOLDVR_ERROR_ARGUMENT);
    foldvr_package_close(nullptr);  // harmless
}

TEST(RuntimeCApi, GlslDeclaresTheRefinement) {
    const std::string glsl = foldvr_redirection_glsl();
    for (const char* name : {"vec2 foldvrRefine(vec2 p, vec2 mapped, vec2 localMaxMapped, vec4 jacobian)", "uFoldvrFeatureBuffer",
                             "uFoldvrOrigin", "uFoldvrOffset", "uFoldvrTexelSize", "uFoldvrSize", "uFoldvrEpsilon", "uFoldvrSMax"})
        EXPECT_NE(glsl.find(name), std::string::npos) << name;
    EXPECT_NE(glsl.rfind("#version", 0), 0u);  // the engine's shader has its own
    EXPECT_EQ(glsl.find("\n#version"), std::string::npos);
}

TEST(RuntimeCApi, OnePackageReadFromManyThreads) {
    const OpenPackage open(test::rigidPackage(6, 4, kMotion));
    std::vector<float> points;
    for (int i = 0; i < 2000; ++i) points.insert(points.end(), {float(i % 61) * 0.1f - 0.5f, 1.0f, float(i % 43) * 0.1f - 0.2f});
    std::vector<float> sequential(points.size());
    ASSERT_EQ(foldvr_map_points(open.package, points.data(), points.size() / 3, sequential.data()), FOLDVR_OK);
    std::vector<std::vector<float>> results(4, std::vector<float>(points.size()));
    std::vector<std::thread> threads;
    for (auto& r : results)
        threads.emplace_back([&] { foldvr_map_points(open.package, points.data(), points.size() / 3, r.data()); });
    for (auto& t : threads) t.join();
    for (const auto& r : results) EXPECT_EQ(r, sequential);
}

}  // namespace
}  // namespace foldvr
