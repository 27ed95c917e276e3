// Atlas A: chart layout on scenes built in code with known answers, the invariants every atlas must keep, the
// chart-respecting blur, determinism, and the build time on a real dense scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

namespace foldvr {
namespace {

// A scene of loose triangles (three vertices each, nothing shared: welding must find the connectivity).
struct SceneBuilder {
    Scene scene;
    void triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        for (const glm::vec3& p : {a, b, c}) {
            scene.indices.push_back(std::uint32_t(scene.vertices.size()));
            scene.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(0)});
        }
    }
    void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {  // corners in order around the quad
        triangle(a, b, c);
        triangle(a, c, d);
    }
    // Axis-aligned box from lo to hi, faces pointing out.
    void box(glm::vec3 lo, glm::vec3 hi) {
        auto p = [&](int x, int y, int z) { return glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z); };
        quad(p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1));
        quad(p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0));
        quad(p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0));
        quad(p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1));
        quad(p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1));
        quad(p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0));
    }
    // Latitude-longitude sphere: curved, so it falls into many charts.
    void sphere(glm::vec3 centre, float radius, int slices, int stacks) {
        auto at = [&](int i, int j) {
            const double phi = 2 * std::numbers::pi * i / slices, theta = std::numbers::pi * j / stacks;
            return centre + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        };
        for (int j = 0; j < stacks; ++j)
            for (int i = 0; i < slices; ++i) {
                if (j > 0) triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                if (j < stacks - 1) triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
            }
    }
    Scene done() {
        scene.ranges = {{0, std::uint32_t(scene.indices.size()), -1, false}};
        return scene;
    }
};

Scene quadScene() {
    SceneBuilder b;
    b.quad({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0});  // 2 m x 1 m in the XY plane
    return b.done();
}

Scene cubeScene() {
    SceneBuilder b;
    b.box({0, 0, 0}, {1, 1, 1});
    return b.done();
}

// Boxes of several sizes, a sphere, a tilted quad and two degenerate triangles.
Scene mixedScene() {
    SceneBuilder b;
    b.box({0, 0, 0}, {4, 0.2f, 3});
    b.box({1, 0.2f, 1}, {1.7f, 2.5f, 1.4f});
    b.box({-3, 0, -2}, {-2.95f, 0.05f, -1.9f});
    b.sphere({3, 1.5f, -2}, 0.8f, 24, 12);
    b.quad({-2, 1, 2}, {-1, 1.5f, 2.2f}, {-1, 2.5f, 2.4f}, {-2, 2, 2.2f});
    b.triangle({5, 0, 0}, {5, 0, 0}, {5, 0, 0});  // a point
    b.triangle({6, 0, 0}, {6.5f, 0, 0}, {7, 0, 0});  // collinear
    return b.done();
}

// 10,000 triangles of 1 mm: a 100 x 50 grid of 1 mm quads.
Scene tinyTriangleScene() {
    SceneBuilder b;
    const float mm = 0.001f;
    for (int j = 0; j < 50; ++j)
        for (int i = 0; i < 100; ++i)
            b.quad({i * mm, 0, j * mm}, {i * mm, 0, (j + 1) * mm}, {(i + 1) * mm, 0, (j + 1) * mm}, {(i + 1) * mm, 0, j * mm});
    return b.done();
}

// A spiral ramp of two turns (inner radius 1 m, outer 2 m, 0.5 m rise per turn): its normals stay within 5 degrees
// of up, so the normal cone alone would make one chart whose turns overlap in the plane.
Scene spiralRampScene() {
    SceneBuilder b;
    const int segments = 64, turns = 2;
    auto at = [&](int i, float r) {
        const double a = 2 * std::numbers::pi * i / segments;
        return glm::vec3(r * std::cos(a), 0.5f * float(i) / segments, -r * std::sin(a));
    };
    for (int i = 0; i < segments * turns; ++i) b.quad(at(i, 1), at(i, 2), at(i + 1, 2), at(i + 1, 1));
    return b.done();
}

Atlas build(const Scene& scene, AtlasOptions options = {}) {
    RecordingContext context;
    return buildAtlas(scene, options, context);
}

glm::vec2 uvOf(const Atlas& atlas, size_t t, int k) { return glm::vec2(atlas.cornerUv[3 * t + k]); }

// Barycentrics (b1, b2) of p in the 2D triangle (a, b, c).
glm::dvec2 barycentric2(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const glm::dvec2 ab = b - a, ac = c - a, ap = p - a;
    const double det = ab.x * ac.y - ac.x * ab.y;
    return {(ap.x * ac.y - ac.x * ap.y) / det, (ab.x * ap.y - ap.x * ab.y) / det};
}

// What every atlas must satisfy, whatever the scene.
void expectInvariants(const Scene& scene, const Atlas& atlas, int gutter) {
    const size_t side = size_t(atlas.pageSize), texels = size_t(atlas.pageCount) * side * side;
    ASSERT_EQ(atlas.texelTriangle.size(), texels);
    ASSERT_EQ(atlas.texelChart.size(), texels);
    ASSERT_EQ(atlas.texelBarycentric.size(), texels);
    ASSERT_EQ(atlas.triangleChart.size(), scene.triangleCount());
    ASSERT_EQ(atlas.cornerUv.size(), 3 * scene.triangleCount());

    std::vector<size_t> texelsOfTriangle(scene.triangleCount(), 0);
    std::vector<int> chartPage(atlas.chartCount, -1);
    size_t used = 0, failures = 0;
    for (size_t i = 0; i < texels && failures < 10; ++i) {
        const std::int32_t t = atlas.texelTriangle[i], c = atlas.texelChart[i];
        if ((t < 0) != (c < 0)) {
            ADD_FAILURE() << "texel " << i << " has a triangle xor a chart";
            ++failures;
            continue;
        }
        if (t < 0) continue;
        ++used;
        ++texelsOfTriangle[t];
        // Charts never overlap: the texel's triangle belongs to the texel's chart.
        if (atlas.triangleChart[t] != c) ++failures, ADD_FAILURE() << "texel " << i << " of chart " << c << " holds triangle " << t << " of chart " << atlas.triangleChart[t];
        const int page = int(i / (side * side));
        if (chartPage[c] < 0) chartPage[c] = page;
        if (chartPage[c] != page) ++failures, ADD_FAILURE() << "chart " << c << " spans pages";
        const glm::vec2 b = atlas.texelBarycentric[i];
        if (!(b.x >= 0 && b.y >= 0 && b.x + b.y <= 1.0f + 1e-6f)) ++failures, ADD_FAILURE() << "barycentrics " << b.x << ", " << b.y;
        // The texel's sample point, mapped through the corner UVs, is the texel centre (inside its triangle) or
        // within the dilation radius of it.
        for (int k = 0; k < 3; ++k)
            if (int(atlas.cornerUv[3 * t + k].z) != page) ++failures, ADD_FAILURE() << "corner page of triangle " << t;
        const glm::dvec2 u0 = uvOf(atlas, t, 0), u1 = uvOf(atlas, t, 1), u2 = uvOf(atlas, t, 2);
        const glm::dvec2 sample = (u0 * (1.0 - b.x - b.y) + u1 * double(b.x) + u2 * double(b.y)) * double(side);
        const size_t local = i % (side * side);
        const glm::dvec2 centre(double(local % side) + 0.5, double(local / side) + 0.5);
        const double distance = glm::length(sample - centre);
        const bool single = u0 == u1 && u1 == u2;
        bool inside = false;
        if (!single) {
            const glm::dvec2 q = barycentric2(centre, u0 * double(side), u1 * double(side), u2 * double(side));
            inside = q.x > 1e-4 && q.y > 1e-4 && q.x + q.y < 1 - 1e-4;
        }
        const double limit = inside || single ? 1e-3 : std::sqrt(2.0) + 1e-3;
        if (distance > limit) ++failures, ADD_FAILURE() << "texel " << i << " samples " << distance << " texels from its centre";
    }
    EXPECT_EQ(used, atlas.usedTexels);
    // At least one texel per triangle.
    size_t without = 0;
    for (size_t t = 0; t < scene.triangleCount(); ++t) without += texelsOfTriangle[t] == 0;
    EXPECT_EQ(without, 0u) << "triangles without a texel";
    for (size_t t = 0; t < scene.triangleCount(); ++t)
        ASSERT_TRUE(atlas.triangleChart[t] >= 0 && size_t(atlas.triangleChart[t]) < atlas.chartCount);

    // Gutters: along every row and column, two non-empty texels of different charts have >= gutter empty
    // texels between them.
    size_t tooClose = 0;
    for (int page = 0; page < atlas.pageCount; ++page)
        for (int axis = 0; axis < 2; ++axis)
            for (int line = 0; line < atlas.pageSize; ++line) {
                int lastChart = -1, lastAt = 0;
                for (int s = 0; s < atlas.pageSize; ++s) {
                    const size_t i = axis == 0 ? atlas.texelIndex(page, s, line) : atlas.texelIndex(page, line, s);
                    const int c = atlas.texelChart[i];
                    if (c < 0) continue;
                    if (lastChart >= 0 && c != lastChart && s - lastAt - 1 < gutter) ++tooClose;
                    lastChart = c;
                    lastAt = s;
                }
            }
    EXPECT_EQ(tooClose, 0u) << "texel pairs of different charts closer than the gutter";
}

// Sampling each triangle at its centroid through its corner UVs finds a texel whose sample point is near the
// centroid in 3D (within `metres`): no triangle reads another surface's texels.
void expectCentroidsFindTheirSurface(const Scene& scene, const Atlas& atlas, float metres) {
    size_t far = 0;
    for (size_t t = 0; t < scene.triangleCount(); ++t) {
        glm::vec3 uv(0.0f), centroid(0.0f);
        for (int k = 0; k < 3; ++k) {
            uv += atlas.cornerUv[3 * t + k] / 3.0f;
            centroid += scene.vertices[scene.indices[3 * t + k]].position / 3.0f;
        }
        const int x = std::min(atlas.pageSize - 1, int(uv.x * atlas.pageSize));
        const int y = std::min(atlas.pageSize - 1, int(uv.y * atlas.pageSize));
        const size_t i = atlas.texelIndex(int(std::lround(uv.z)), x, y);
        if (atlas.texelTriangle[i] < 0 || glm::length(atlas.texelPosition(scene, i) - centroid) > metres) ++far;
    }
    EXPECT_EQ(far, 0u) << "triangles whose centroid samples a texel of another place";
}

TEST(AtlasLayout, QuadCoversTwoHundredTexelsInOneChart) {
    const Scene scene = quadScene();
    const Atlas atlas = build(scene);
    expectInvariants(scene, atlas, 2);
    EXPECT_EQ(atlas.chartCount, 1u);
    EXPECT_EQ(atlas.pageCount, 1);
    EXPECT_EQ(atlas.coveredTexels, 200u);  // 2 m x 1 m at 10 texels per metre
    EXPECT_LE(atlas.usedTexels, 22u * 12u);  // plus at most one ring of dilation
    std::vector<glm::vec3> covered;
    for (size_t i = 0; i < atlas.texelTriangle.size(); ++i) {
        if (atlas.texelTriangle[i] < 0) continue;
        const glm::vec3 p = atlas.texelPosition(scene, i);
        EXPECT_NEAR(p.z, 0.0f, 1e-6f);
        EXPECT_TRUE(p.x >= -1e-5f && p.x <= 2 + 1e-5f && p.y >= -1e-5f && p.y <= 1 + 1e-5f) << p.x << ", " << p.y;
        // Texels inside the quad: their centres lie at least half a texel inside.
        if (p.x > 0.04f && p.x < 1.96f && p.y > 0.04f && p.y < 0.96f) covered.push_back(p);
    }
    ASSERT_EQ(covered.size(), 200u);
    // They form the 0.1 m grid: each has its nearest other covered texel 0.1 m away.
    for (const glm::vec3& p : covered) {
        float nearest = 1e9f;
        for (const glm::vec3& q : covered)
            if (&p != &q) nearest = std::min(nearest, glm::length(p - q));
        EXPECT_NEAR(nearest, 0.1f, 1e-4f);
    }
}

TEST(AtlasLayout, CubeGivesSixChartsOfOneFaceEach) {
    const Scene scene = cubeScene();
    const Atlas atlas = build(scene);
    expectInvariants(scene, atlas, 2);
    EXPECT_EQ(atlas.chartCount, 6u);
    EXPECT_EQ(atlas.singleTexelCharts, 0u);
    EXPECT_EQ(atlas.coveredTexels, 600u);  // 6 faces of 10 x 10 texels
    // Both triangles of a face share its chart; faces do not.
    std::set<int> charts;
    for (size_t face = 0; face < 6; ++face) {
        EXPECT_EQ(atlas.triangleChart[2 * face], atlas.triangleChart[2 * face + 1]);
        charts.insert(atlas.triangleChart[2 * face]);
    }
    EXPECT_EQ(charts.size(), 6u);
    // Every texel's sample point lies on its chart's face plane.
    for (size_t i = 0; i < atlas.texelTriangle.size(); ++i) {
        const std::int32_t t = atlas.texelTriangle[i];
        if (t < 0) continue;
        const glm::vec3 p = atlas.texelPosition(scene, i);
        const glm::vec3 a = scene.vertices[3 * t].position, b = scene.vertices[3 * t + 1].position, c = scene.vertices[3 * t + 2].position;
        EXPECT_NEAR(glm::dot(p - a, glm::normalize(glm::cross(b - a, c - a))), 0.0f, 1e-5f);
    }
}

TEST(AtlasLayout, TinyTrianglesEachGetATexel) {
    const Scene scene = tinyTriangleScene();
    ASSERT_EQ(scene.triangleCount(), 10000u);
    const Atlas atlas = build(scene);
    expectInvariants(scene, atlas, 2);
    EXPECT_GE(atlas.singleTexelCharts, 9990u);  // a 10 x 5 cm patch has at most a few texel centres
    // A single-texel triangle's texel samples its centroid.
    for (size_t t = 0; t < scene.triangleCount(); t += 997) {
        const glm::vec3 uv = atlas.cornerUv[3 * t];
        const size_t i = atlas.texelIndex(int(uv.z), int(uv.x * atlas.pageSize), int(uv.y * atlas.pageSize));
        EXPECT_EQ(atlas.texelTriangle[i], std::int32_t(t));
    }
}

TEST(AtlasLayout, DegenerateTrianglesGetATexel) {
    const Scene scene = mixedScene();
    const Atlas atlas = build(scene);
    expectInvariants(scene, atlas, 2);
    const size_t last = scene.triangleCount() - 1;
    for (size_t t : {last - 1, last}) {
        const glm::vec3 uv = atlas.cornerUv[3 * t];
        const size_t i = atlas.texelIndex(int(uv.z), int(uv.x * atlas.pageSize), int(uv.y * atlas.pageSize));
        EXPECT_EQ(atlas.texelTriangle[i], std::int32_t(t));
    }
}

// Each corner UV, looked up in the atlas, gives a texel whose sample point is within a texel of the vertex.
void expectCornersMapBack(const Scene& scene, const Atlas& atlas) {
    const float texel = float(1.0 / atlas.texelsPerMetre);
    size_t far = 0;
    for (size_t t = 0; t < scene.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 uv = atlas.cornerUv[3 * t + k];
            const int x = std::min(atlas.pageSize - 1, int(uv.x * atlas.pageSize));
            const int y = std::min(atlas.pageSize - 1, int(uv.y * atlas.pageSize));
            const size_t i = atlas.texelIndex(int(uv.z), x, y);
            ASSERT_GE(atlas.texelTriangle[i], 0) << "corner " << k << " of triangle " << t << " maps to an empty texel";
            const glm::vec3 vertex = scene.vertices[scene.indices[3 * t + k]].position;
            if (glm::length(atlas.texelPosition(scene, i) - vertex) > texel) ++far;
        }
    EXPECT_EQ(far, 0u) << "corners mapping back more than a texel from their vertex";
}

TEST(AtlasLayout, CornerUvsMapBackToTheirVertices) {
    expectCornersMapBack(quadScene(), build(quadScene()));
    expectCornersMapBack(cubeScene(), build(cubeScene()));
    expectCornersMapBack(tinyTriangleScene(), build(tinyTriangleScene()));
}

TEST(AtlasLayout, ChartsNeverOverlapAndGuttersSeparateThem) {
    const Scene scene = mixedScene();
    for (int gutter : {0, 2, 5}) {
        AtlasOptions options;
        options.gutter = gutter;
        const Atlas atlas = build(scene, options);
        EXPECT_GT(atlas.chartCount, 20u);  // the sphere alone is cut into many
        expectInvariants(scene, atlas, gutter);
        expectCentroidsFindTheirSurface(scene, atlas, 0.15f);
    }
}

TEST(AtlasLayout, SelfOverlappingChartIsSplit) {
    const Scene scene = spiralRampScene();
    RecordingContext context;
    const Atlas atlas = buildAtlas(scene, AtlasOptions{}, context);
    expectInvariants(scene, atlas, 2);
    EXPECT_GE(atlas.chartCount - atlas.singleTexelCharts, 2u);  // one chart per turn at least
    EXPECT_NE(context.infos.find("split off"), std::string::npos) << context.infos;
    expectCentroidsFindTheirSurface(scene, atlas, 0.15f);  // 1.5 texels; the turns lie 0.5 m apart
}

TEST(AtlasLayout, SeveralPagesWhenOneIsTooSmall) {
    const Scene scene = mixedScene();
    AtlasOptions options;
    options.maxPageSize = 64;
    const Atlas atlas = build(scene, options);
    EXPECT_GT(atlas.pageCount, 1);
    EXPECT_EQ(atlas.pageSize, 64);
    expectInvariants(scene, atlas, options.gutter);
}

TEST(AtlasLayout, ChartLargerThanAPageIsScaledDownWithAWarning) {
    SceneBuilder b;
    b.quad({0, 0, 0}, {0, 0, 20}, {20, 0, 20}, {20, 0, 0});  // 20 m at 10 texels/m = 200 texels > 64
    const Scene scene = b.done();
    AtlasOptions options;
    options.maxPageSize = 64;
    RecordingContext context;
    const Atlas atlas = buildAtlas(scene, options, context);
    EXPECT_NE(context.warnings.find("lower density"), std::string::npos) << context.warnings;
    EXPECT_EQ(atlas.pageCount, 1);
    expectInvariants(scene, atlas, options.gutter);
}

TEST(AtlasLayout, EmptySceneGivesAnEmptyAtlas) {
    const Atlas atlas = build(Scene{});
    EXPECT_EQ(atlas.pageCount, 0);
    EXPECT_EQ(atlas.chartCount, 0u);
    EXPECT_TRUE(atlas.texelTriangle.empty());
    std::vector<float> layer;
    blurWithinCharts(atlas, layer, 1.0);
}

TEST(AtlasLayout, InvalidOptionsAreRefused) {
    const Scene scene = quadScene();
    RecordingContext context;
    AtlasOptions o;
    o.texelsPerMetre = 0;
    EXPECT_THROW(buildAtlas(scene, o, context), InputError);
    o = {};
    o.gutter = -1;
    EXPECT_THROW(buildAtlas(scene, o, context), InputError);
    o = {};
    o.chartNormalConeDegrees = 90;
    EXPECT_THROW(buildAtlas(scene, o, context), InputError);
    o = {};
    o.maxPageSize = 8;
    EXPECT_THROW(buildAtlas(scene, o, context), InputError);
}

TEST(AtlasLayout, BuildIsDeterministic) {
    const Scene scene = mixedScene();
    const Atlas a = build(scene), b = build(scene);
    EXPECT_EQ(a.pageSize, b.pageSize);
    EXPECT_EQ(a.pageCount, b.pageCount);
    EXPECT_EQ(a.chartCount, b.chartCount);
    EXPECT_TRUE(a.texelTriangle == b.texelTriangle);
    EXPECT_TRUE(a.texelChart == b.texelChart);
    EXPECT_TRUE(a.texelBarycentric == b.texelBarycentric);
    EXPECT_TRUE(a.cornerUv == b.cornerUv);
    EXPECT_TRUE(a.triangleChart == b.triangleChart);
}

// Charts that touch in the texture (gutter 0), so that a blur ignoring charts would mix them.
Atlas touchingCharts(const Scene& scene) {
    AtlasOptions options;
    options.gutter = 0;
    const Atlas atlas = build(scene, options);
    size_t touching = 0;
    for (int y = 0; y < atlas.pageSize; ++y)
        for (int x = 0; x + 1 < atlas.pageSize; ++x) {
            const int a = atlas.texelChart[atlas.texelIndex(0, x, y)], b = atlas.texelChart[atlas.texelIndex(0, x + 1, y)];
            touching += a >= 0 && b >= 0 && a != b;
        }
    EXPECT_GT(touching, 0u) << "the test needs charts adjacent in the texture";
    return atlas;
}

TEST(AtlasBlur, NeverCarriesValuesIntoAnotherChart) {
    const Scene scene = mixedScene();
    const Atlas atlas = touchingCharts(scene);
    for (std::int32_t chosen : {0, 1, 5}) {
        std::vector<float> layer(atlas.texelChart.size());
        for (size_t i = 0; i < layer.size(); ++i) layer[i] = atlas.texelChart[i] == chosen ? 1.0f : 0.0f;
        blurWithinCharts(atlas, layer, 2.0);
        size_t leaked = 0, changed = 0;
        for (size_t i = 0; i < layer.size(); ++i) {
            if (atlas.texelChart[i] == chosen) changed += std::abs(layer[i] - 1.0f) > 1e-6f;
            else leaked += layer[i] != 0.0f;
        }
        EXPECT_EQ(leaked, 0u) << "chart " << chosen;
        EXPECT_EQ(changed, 0u) << "a constant chart stays constant";
    }
}

TEST(AtlasBlur, SmoothsWithinAChart) {
    const Scene scene = quadScene();  // one 22 x 12 chart
    const Atlas atlas = build(scene);
    // A texel in the middle of the chart, with its whole 5x5 window inside it.
    size_t centre = 0;
    for (size_t i = 0; i < atlas.texelTriangle.size(); ++i)
        if (atlas.texelTriangle[i] >= 0 && glm::length(atlas.texelPosition(scene, i) - glm::vec3(1.05f, 0.45f, 0)) < 0.01f) centre = i;
    ASSERT_GE(atlas.texelTriangle[centre], 0);
    std::vector<float> layer(atlas.texelChart.size(), 0.0f);
    layer[centre] = 1.0f;
    blurWithinCharts(atlas, layer, 1.0);
    // Interior: the centre keeps its weight over the whole 5x5 kernel, (sum over -2..2 of exp(-d^2 / 2))^2.
    const double row = 1 + 2 * std::exp(-0.5) + 2 * std::exp(-2.0);
    EXPECT_NEAR(layer[centre], 1.0 / (row * row), 1e-5);
    const size_t side = size_t(atlas.pageSize);
    EXPECT_NEAR(layer[centre + 1], std::exp(-0.5) / (row * row), 1e-5);
    EXPECT_NEAR(layer[centre - side], std::exp(-0.5) / (row * row), 1e-5);
    EXPECT_NEAR(layer[centre + 2 * side + 2], std::exp(-4.0) / (row * row), 1e-5);
    EXPECT_EQ(layer[centre + 3], 0.0f);  // outside the 5x5 window
}

TEST(AtlasBlur, RefusesABadSigmaOrLayer) {
    const Atlas atlas = build(quadScene());
    std::vector<float> layer(atlas.texelChart.size(), 0.0f);
    EXPECT_THROW(blurWithinCharts(atlas, layer, 0.0), InputError);
    std::vector<float> wrong(3, 0.0f);
    EXPECT_THROW(blurWithinCharts(atlas, wrong, 1.0), InternalError);
}

// The real dense scenes: timing and atlas size (printed), and the invariants.
void buildSharedScene(const std::string& name) {
    const auto folder = test::sharedScenePath(name);
    if (folder.empty()) GTEST_SKIP() << "shared scenes absent";
    RecordingContext context;
    GltfLoadOptions load;
    load.loadImages = false;
    const Scene scene = loadGltf((folder / "scene.gltf").string(), context, load);
    const auto start = std::chrono::steady_clock::now();
    const Atlas atlas = buildAtlas(scene, AtlasOptions{}, context);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ atlas    ] %s: %zu triangles, %.2f s, %d page(s) of %d^2, %zu texels used (%zu covered), %zu charts "
                "(%zu single-texel)\n",
                name.c_str(), scene.triangleCount(), seconds, atlas.pageCount, atlas.pageSize, atlas.usedTexels,
                atlas.coveredTexels, atlas.chartCount, atlas.singleTexelCharts);
    std::printf("[ atlas    ] %s", (context.infos + context.warnings).c_str());
    expectInvariants(scene, atlas, AtlasOptions{}.gutter);
    expectCentroidsFindTheirSurface(scene, atlas, 0.15f);
    std::vector<float> layer(atlas.texelChart.size(), 1.0f);
    const auto blurStart = std::chrono::steady_clock::now();
    blurWithinCharts(atlas, layer, 1.0);
    std::printf("[ atlas    ] blur %.2f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - blurStart).count());
}

TEST(AtlasSharedScenes, UnderworksGallery) { buildSharedScene("underworks_gallery"); }
TEST(AtlasSharedScenes, Spirit3Gallery) { buildSharedScene("spirit3_gallery"); }
TEST(AtlasSharedScenes, Spirit3Corridors) { buildSharedScene("spirit3_corridors"); }
TEST(AtlasSharedScenes, UnderworksWarehouse) { buildSharedScene("underworks_warehouse"); }

}  // namespace
}  // namespace foldvr
