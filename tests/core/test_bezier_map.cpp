// The virtual-to-physical Bezier map (bezier_map.h): patch algebra, inverse bilinear map, exact reproduction of
// identity, rigid and affine foldings, continuity across quads, around inner corners and beside thin walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

using test::MeshBuilder;
using test::lShape;

using Quad4 = std::array<glm::dvec2, 4>;
using Warp = std::function<glm::dvec2(glm::dvec2)>;

// Builds a navigation mesh from axis-aligned boxes [x0,x1] x [z0,z1], sharing vertices with equal coordinates.
NavMesh corridors() { return test::thinWallCorridors(); }

NavMesh grid(int n) {
    MeshBuilder b;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) b.box(i, j, i + 1, j + 1);
    return b.build("grid");
}

std::vector<glm::dvec2> warpVertices(const NavMesh& m, const Warp& warp) {
    std::vector<glm::dvec2> out(m.vertexCount());
    for (size_t v = 0; v < out.size(); ++v) out[v] = warp(m.vertex(int(v)));
    return out;
}
// Masses: the warped M midpoints, plus `extra(edge index)`.
std::vector<glm::dvec2> warpMidpoints(const NavMesh& m, const Warp& warp,
                                      const std::function<glm::dvec2(size_t)>& extra = nullptr) {
    std::vector<glm::dvec2> out;
    const auto edges = m.interiorEdges();
    for (size_t e = 0; e < edges.size(); ++e)
        out.push_back(warp((m.vertex(edges[e].v0) + m.vertex(edges[e].v1)) * 0.5) + (extra ? extra(e) : glm::dvec2(0.0)));
    return out;
}
BezierMap makeMap(const NavMesh& m, const Warp& warp, const std::function<glm::dvec2(size_t)>& extra = nullptr) {
    return BezierMap(m.quadMesh(), warpVertices(m, warp), warpMidpoints(m, warp, extra));
}

double spectralNorm(const glm::dmat2& j) {
    const glm::dmat2 a = glm::transpose(j) * j;
    const double tr = a[0][0] + a[1][1], det = glm::determinant(a);
    return std::sqrt(0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det)));
}

// A random strictly convex quad: 4 points on an ellipse at sorted angles at least 0.3 rad apart, counter-clockwise
// in (x, z) seen from +Y (clockwise in the usual x-right, y-up plane).
Quad4 randomConvexQuad(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::array<double, 4> angles;
    for (;;) {
        for (double& a : angles) a = 2 * M_PI * u(rng);
        std::sort(angles.begin(), angles.end());
        bool ok = angles[0] + 2 * M_PI - angles[3] > 0.3;
        for (int k = 0; k < 3; ++k) ok = ok && angles[size_t(k + 1)] - angles[size_t(k)] > 0.3;
        if (ok) break;
    }
    const glm::dvec2 centre(10 * u(rng) - 5, 10 * u(rng) - 5), radii(0.2 + 3 * u(rng), 0.2 + 3 * u(rng));
    Quad4 q;
    for (int k = 0; k < 4; ++k)
        q[size_t(k)] = centre + radii * glm::dvec2(std::cos(-angles[size_t(k)]), std::sin(-angles[size_t(k)]));
    return q;
}

std::array<glm::dvec2, 4> averagedMidpoints(const Quad4& c) {
    return {(c[0] + c[1]) * 0.5, (c[1] + c[2]) * 0.5, (c[2] + c[3]) * 0.5, (c[3] + c[0]) * 0.5};
}

TEST(BezierPatch, BilinearNetIsTheBilinearMap) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const Quad4 q = randomConvexQuad(rng);
        const BezierNet net = bezier::bilinearNet(q);
        const glm::dvec2 mean = (q[0] + q[1] + q[2] + q[3]) * 0.25;
        EXPECT_LT(glm::length(net.p[4] - mean), 1e-14);  // the Coons centre of averaged midpoints is the corner mean
        const glm::dvec2 st(u(rng), u(rng));
        EXPECT_LT(glm::length(bezier::evaluate(net, st) - bezier::bilinear(q, st)), 1e-12);
    }
}

TEST(BezierPatch, AffineImageOfTheNetMapsAffinely) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const Quad4 q = randomConvexQuad(rng);
        const glm::dmat2 a(2 + u(rng), u(rng), u(rng), 1.5 + u(rng));
        const glm::dvec2 b(5 * u(rng), 5 * u(rng));
        const auto affine = [&](glm::dvec2 x) { return a * x + b; };
        Quad4 c2;
        std::array<glm::dvec2, 4> m2;
        const auto m = averagedMidpoints(q);
        for (int k = 0; k < 4; ++k) c2[size_t(k)] = affine(q[size_t(k)]), m2[size_t(k)] = affine(m[size_t(k)]);
        const BezierNet folded = bezier::foldedNet(c2, m2);
        for (int s = 0; s < 5; ++s) {
            const glm::dvec2 st(0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng));
            EXPECT_LT(glm::length(bezier::evaluate(folded, st) - affine(bezier::bilinear(q, st))), 1e-12);
        }
    }
}

TEST(BezierPatch, InverseBilinearRoundTrip) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Quad4> quads;
    for (int k = 0; k < 300; ++k) quads.push_back(randomConvexQuad(rng));
    quads.push_back({glm::dvec2(0, 0), {0, 1}, {1, 1}, {1, 0}});               // square
    quads.push_back({glm::dvec2(0, 0), {0.5, 1}, {2.5, 1}, {2, 0}});           // parallelogram (k2 = 0)
    quads.push_back({glm::dvec2(0, 0), {0.5, 1}, {1.5, 1}, {2, 0}});           // trapezoid
    quads.push_back({glm::dvec2(0, 0), {0, 1}, {1, 1 + 1e-4}, {2, 0}});        // near-degenerate: corner 2 ~ 180 deg
    quads.push_back({glm::dvec2(0, 0), {0, 1e-3}, {1, 1e-3}, {1, 0}});         // sliver, 1000:1
    quads.push_back({glm::dvec2(0, 0), {0, 1}, {1, 1.0000001}, {1, 0}});       // almost a parallelogram (tiny k2)
    for (const Quad4& q : quads) {
        const double size = glm::length(q[2] - q[0]) + glm::length(q[3] - q[1]);
        for (int k = 0; k < 20; ++k) {
            glm::dvec2 st(u(rng), u(rng));
            if (k < 4) st = glm::dvec2(k & 1, k >> 1);   // corners
            if (k == 4) st = glm::dvec2(0.5, 0.0);       // edges
            if (k == 5) st = glm::dvec2(1.0, 0.3);
            const glm::dvec2 p = bezier::bilinear(q, st);
            const glm::dvec2 back = bezier::invertBilinear(q, p);
            EXPECT_LT(glm::length(bezier::bilinear(q, back) - p), 1e-12 * size) << "quad " << q[2].x << " st " << st.x;
            EXPECT_LT(glm::length(back - st), 1e-8);
        }
    }
}

TEST(BezierMap, IdentityFoldingIsIdentityEverywhere) {
    const NavMesh m = lShape();
    const BezierMap map = makeMap(m, [](glm::dvec2 p) { return p; });
    for (double x = -3.0; x <= 6.0; x += 0.0737)
        for (double z = -3.0; z <= 6.0; z += 0.0911) {
            const glm::dvec2 p(x, z);
            ASSERT_LT(glm::length(map.map(p) - p), 1e-12) << x << " " << z;
            const glm::dmat2 j = map.jacobian(p);
            const double tolerance = m.locate(p) >= 0 ? 1e-12 : 1e-6;  // outside: central differences
            EXPECT_LT(spectralNorm(j - glm::dmat2(1.0)), tolerance) << x << " " << z;
        }
    EXPECT_LT(glm::length(map.map({40.0, -25.0}) - glm::dvec2(40.0, -25.0)), 1e-12);
}

TEST(BezierMap, RigidFoldingIsThatMotionEverywhere) {
    const NavMesh m = lShape();
    const double angle = 0.7;
    const glm::dmat2 r(std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle));
    const glm::dvec2 t(3.5, -1.25);
    const Warp rigid = [&](glm::dvec2 p) { return r * p + t; };
    const BezierMap map = makeMap(m, rigid);
    for (double x = -3.0; x <= 6.0; x += 0.0737)
        for (double z = -3.0; z <= 6.0; z += 0.0911) {
            const glm::dvec2 p(x, z);
            ASSERT_LT(glm::length(map.map(p) - rigid(p)), 1e-9) << x << " " << z;
            ASSERT_LT(glm::length(map.mapFrom(int(m.faceCount()) - 1, p) - rigid(p)), 1e-9) << x << " " << z;
        }
    for (glm::dvec2 far : {glm::dvec2(25, 3), glm::dvec2(-20, -20), glm::dvec2(1.5, 30)})
        EXPECT_LT(glm::length(map.map(far) - rigid(far)), 1e-9);
    EXPECT_NEAR(map.frame(2).cosAngle, std::cos(angle), 1e-12);
    EXPECT_NEAR(map.frame(2).sinAngle, std::sin(angle), 1e-12);
}

TEST(BezierMap, QuadWithAffineNetMapsAffinely) {
    MeshBuilder b;  // a strip of three quads; quad 0 = [0,1] x [0,1]
    b.box(0, 0, 1, 1);
    b.box(1, 0, 2.5, 1);
    b.box(2.5, 0, 3, 1);
    const NavMesh m = b.build("strip");
    const glm::dmat2 a(1.3, 0.2, -0.4, 0.8);  // shear + scale
    const glm::dvec2 shift(0.5, 2.0);
    const Warp affine = [&](glm::dvec2 p) { return a * p + shift; };
    // Beyond x = 1 the folding is not affine: bent far vertices and a moved mass on the edge x = 2.5.
    const Warp bent = [&](glm::dvec2 p) { return p.x > 1.5 ? affine(p) + glm::dvec2(0.2 * p.y, 0.3) : affine(p); };
    const auto edges = m.interiorEdges();
    const BezierMap map(m.quadMesh(), warpVertices(m, bent), warpMidpoints(m, bent, [&](size_t e) {
        const double x = m.vertex(edges[e].v0).x;
        return x > 2.0 ? glm::dvec2(0.1, -0.2) : glm::dvec2(0.0);
    }));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 500; ++k) {
        const glm::dvec2 p(u(rng), u(rng));
        ASSERT_LT(glm::length(map.map(p) - affine(p)), 1e-12) << p.x << " " << p.y;
        EXPECT_LT(spectralNorm(map.jacobian(p) - a), 1e-12);
    }
    EXPECT_GT(glm::length(map.map({2.7, 0.5}) - affine({2.7, 0.5})), 0.1);  // the rest of the strip is not affine
}

// Central differences of f (step 1e-6 m: truncation ~1e-12, rounding ~1e-10 relative).
glm::dmat2 jacobianOf(const std::function<glm::dvec2(glm::dvec2)>& f, glm::dvec2 p) {
    const double h = 1e-6;
    return glm::dmat2((f(p + glm::dvec2(h, 0)) - f(p - glm::dvec2(h, 0))) / (2 * h),
                      (f(p + glm::dvec2(0, h)) - f(p - glm::dvec2(0, h))) / (2 * h));
}

// Walks a polyline of samples `spacing` apart and checks that consecutive images never jump more than a small
// multiple of the spacing times the local Jacobian norm of f, and that this distortion stays bounded.
void expectContinuous(const std::function<glm::dvec2(glm::dvec2)>& f, const std::vector<glm::dvec2>& path,
                      double spacing, const std::string& what) {
    constexpr double kJumpFactor = 3.0;  // slack over the first-order estimate |J| * spacing
    constexpr double kMaxStretch = 6.0;  // the foldings below stretch by at most ~2; 6 flags a blow-up
    glm::dvec2 previous = f(path[0]);
    double previousNorm = spectralNorm(jacobianOf(f, path[0]));
    for (size_t i = 1; i < path.size(); ++i) {
        const glm::dvec2 image = f(path[i]);
        const double norm = spectralNorm(jacobianOf(f, path[i]));
        ASSERT_LT(norm, kMaxStretch) << what << " at " << path[i].x << " " << path[i].y;
        const double jump = glm::length(image - previous);
        ASSERT_LT(jump, kJumpFactor * spacing * std::max({1.0, norm, previousNorm}))
            << what << " between " << path[i - 1].x << "," << path[i - 1].y << " and " << path[i].x << "," << path[i].y;
        previous = image;
        previousNorm = norm;
    }
}

std::vector<glm::dvec2> segment(glm::dvec2 a, glm::dvec2 b, double spacing) {
    const int n = int(std::ceil(glm::length(b - a) / spacing));
    std::vector<glm::dvec2> out;
    for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (double(i) / n));
    return out;
}
std::vector<glm::dvec2> circle(glm::dvec2 centre, double radius, double spacing) {
    const int n = int(std::ceil(2 * M_PI * radius / spacing));
    std::vector<glm::dvec2> out;
    for (int i = 0; i <= n; ++i)
        out.push_back(centre + radius * glm::dvec2(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)));
    return out;
}

TEST(BezierMap, ContinuousAcrossQuadsAroundCornersAndAtTheBoundary) {
    const NavMesh m = lShape();
    // A smooth non-rigid warp plus moved masses (the midpoints of the edges around the inner corner).
    const Warp warp = [](glm::dvec2 p) { return glm::dvec2(p.x + 0.15 * p.y * p.y, p.y + 0.1 * std::sin(p.x)); };
    const BezierMap map = makeMap(m, warp, [](size_t e) { return glm::dvec2(e % 2 ? 0.12 : -0.08, e % 3 ? 0.1 : -0.05); });
    const double h = 1e-3;  // metres
    const auto f = [&](glm::dvec2 p) { return map.map(p); };
    expectContinuous(f, segment({-0.7, 0.5}, {3.7, 0.5}, h), h, "z=0.5");
    expectContinuous(f, segment({0.5, -0.7}, {0.5, 3.7}, h), h, "x=0.5");
    expectContinuous(f, segment({-0.5, -0.5}, {2.5, 2.5}, h), h, "diagonal through inner corner");
    expectContinuous(f, segment({1.2, 0.0}, {1.2, 2.5}, h), h, "x=1.2 across the notch");
    for (double r : {0.02, 0.3, 0.9, 2.5}) expectContinuous(f, circle({1, 1}, r, h), h, "inner corner r=" + std::to_string(r));
    expectContinuous(f, circle({3, 0}, 0.4, h), h, "outer corner");
    expectContinuous(f, circle({1.5, 1.5}, 4.0, h), h, "far ring");
}

// A 1.5 m strip of 0.75 m quads bent isometrically around a circle (its middle on radius 1.5 m, as a path turned
// in a small room): a prop 1-3 m beyond the strip's outer edge has one rigid place, on the radius through its foot
// point. Blending the frames of quads far along the bend would pull it toward the circle's centre.
TEST(BezierMap, BeyondABendPropsKeepTheirDistanceFromTheEdge) {
    MeshBuilder b;
    const int length = 12;  // quads along the strip: 9 m, turned by 6 rad
    for (int i = 0; i < length; ++i) b.box(0.75 * i, 0.0, 0.75 * (i + 1), 0.75), b.box(0.75 * i, 0.75, 0.75 * (i + 1), 1.5);
    const NavMesh mesh = b.build("strip");
    const double middle = 1.5, centreline = 0.75;  // radius of the strip's middle line; its z in M
    // (x, z) -> the point at arc length x along the circle (clockwise, so orientation is kept), at radius
    // middle + (z - centreline): the outer edge is z = 1.5.
    const auto bend = [&](glm::dvec2 p) {
        const double angle = -p.x / middle, radius = middle + (p.y - centreline);
        return glm::dvec2(radius * std::cos(angle), radius * std::sin(angle));
    };
    const BezierMap map = makeMap(mesh, bend);
    for (double along : {3.0, 4.5, 6.0})
        for (double beyond : {1.0, 2.0, 3.0}) {
            const glm::dvec2 prop(along, 1.5 + beyond);
            const double radius = glm::length(map.map(prop));
            // Each quad turns by 0.5 rad here, so its rigid frame's normal is up to 0.25 rad off the circle's (3 % of
            // the distance) and the quads within the blend's band add a little; blending every quad within the
            // distance (as this map once did) lands 9-21 % short.
            EXPECT_NEAR(radius, middle + 0.75 + beyond, 0.08 * beyond) << "prop " << along << ", " << beyond << " m beyond";
        }
}

TEST(BezierMap, ThinWallSeparatesRegions) {
    const NavMesh m = corridors();
    // Corridor A (x < 1) stays; corridor B (x > 1.3) slides and tilts, more so far from the joining row.
    const Warp warp = [](glm::dvec2 p) {
        if (p.x < 1.15) return p;
        const double k = (11.0 - p.y) / 11.0;
        return glm::dvec2(p.x + 0.4 * k, p.y + 0.1 * k * (p.x - 1.3));
    };
    const BezierMap map = makeMap(m, warp, [](size_t e) { return glm::dvec2(0.03 * double(e % 3), 0.0); });
    const auto inA = [&](int f) { return m.faceCentroid(f).x < 1.0; };
    const auto inB = [&](int f) { return m.faceCentroid(f).x > 1.3; };
    const std::vector<int> nearA = map.homeRegion({1.05, 3.0}), nearB = map.homeRegion({1.25, 3.0});
    ASSERT_FALSE(nearA.empty());
    ASSERT_FALSE(nearB.empty());
    EXPECT_TRUE(std::is_sorted(nearA.begin(), nearA.end()));
    for (int f : nearA) EXPECT_TRUE(inA(f)) << f;
    for (int f : nearB) EXPECT_TRUE(inB(f)) << f;

    // Across the wall: map() is continuous on each side of the midline and jumps at it (different regions).
    const double h = 1e-3;
    const auto line = segment({0.5003, 3.0}, {1.8003, 3.0}, h);  // no sample on the midline x = 1.15
    std::vector<glm::dvec2> sideA, sideB;
    for (glm::dvec2 p : line) (p.x < 1.15 ? sideA : sideB).push_back(p);
    const auto f = [&](glm::dvec2 p) { return map.map(p); };
    expectContinuous(f, sideA, h, "A side");
    expectContinuous(f, sideB, h, "B side");
    EXPECT_GT(glm::length(map.map(sideB.front()) - map.map(sideA.back())), 0.1);
    // With a fixed home quad (a face mapped as a whole), each region is continuous through the whole wall.
    const int homeA = m.locate({0.5, 3.5}), homeB = m.locate({1.8, 3.5});
    ASSERT_TRUE(inA(homeA) && inB(homeB));
    expectContinuous([&](glm::dvec2 p) { return map.mapFrom(homeA, p); }, segment({0.9, 3.0}, {1.3, 3.0}, h), h, "home A");
    expectContinuous([&](glm::dvec2 p) { return map.mapFrom(homeB, p); }, segment({1.0, 3.0}, {1.4, 3.0}, h), h, "home B");
    EXPECT_LT(glm::length(map.mapFrom(homeB, {1.25, 3.0}) - map.map({1.25, 3.0})), 1e-12);
    // Along the wall, near each face of it, up to and into the joining row.
    expectContinuous(f, segment({1.05, -0.5}, {1.05, 10.5}, h), h, "along A's wall face");
    expectContinuous(f, segment({1.25, -0.5}, {1.25, 10.5}, h), h, "along B's wall face");
    // Faces on top of the wall, each drawn from A's region with the A quad beside it as home: one continuous strip
    // along the wall's middle, up to and into the joining row (there the regions merge, continuously).
    const auto homeBeside = [&](glm::dvec2 p) { return m.locate({0.5, std::clamp(p.y, 0.01, 10.99)}); };
    expectContinuous([&](glm::dvec2 p) { return map.mapFrom(homeBeside(p), p); }, segment({1.15, -0.5}, {1.15, 10.5}, h),
                     h, "A's faces along the wall's middle");
    // Around the wall's open end: each half of the circle (one region each) is continuous, floor and air alike.
    std::vector<glm::dvec2> leftHalf, rightHalf;
    for (glm::dvec2 p : circle({1.15, 0.0}, 0.4, h)) (p.x < 1.15 ? leftHalf : rightHalf).push_back(p);
    std::rotate(rightHalf.begin(), std::find_if(rightHalf.begin(), rightHalf.end(), [](glm::dvec2 p) { return p.y < 0; }),
                rightHalf.end());  // the circle starts on the right half: make it one contiguous arc
    expectContinuous(f, leftHalf, h, "around the wall's open end, A side");
    expectContinuous(f, rightHalf, h, "around the wall's open end, B side");
    expectContinuous([&](glm::dvec2 p) { return map.mapFrom(homeA, p); }, circle({1.15, 0.0}, 0.4, h), h,
                     "around the wall's open end from A");
}

TEST(BezierMap, MapCostPerPoint) {
    const NavMesh m = grid(20);
    const BezierMap map = makeMap(m, [](glm::dvec2 p) { return glm::dvec2(p.x + 0.05 * p.y * p.y, p.y + 0.3 * std::sin(p.x)); },
                                  [](size_t e) { return glm::dvec2(0.02 * double(e % 5), -0.01 * double(e % 3)); });
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> inside(0.0, 20.0), outside(-3.0, 0.0);
    std::vector<glm::dvec2> in, out;
    for (int k = 0; k < 20000; ++k) {
        in.push_back({inside(rng), inside(rng)});
        out.push_back({outside(rng), inside(rng)});
    }
    for (auto* points : {&in, &out}) {
        glm::dvec2 sink(0.0);
        const auto start = std::chrono::steady_clock::now();
        for (glm::dvec2 p : *points) sink += map.map(p);
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
                          double(points->size());
        std::printf("BezierMap::map %s M: %.0f ns per point\n", points == &in ? "inside" : "outside", ns);
        EXPECT_TRUE(std::isfinite(sink.x));
    }
}

}  // namespace
}  // namespace foldvr

namespace foldvr {
namespace {

TEST(BezierMap, NearbyHomesAreOnePerPartOfMPassingNear) {
    const NavMesh m = corridors();  // two arms of a U, 0.3 m apart, joined at z > 10
    const BezierMap map = makeMap(m, [](glm::dvec2 p) { return p; });
    // On the left arm's floor: its own quad (distance 0), then the right arm's nearest quad.
    const glm::dvec2 p(0.6, 5.4);
    const auto homes = map.nearbyHomes(p, 8.0, 6);
    ASSERT_EQ(homes.size(), 2u);
    EXPECT_EQ(homes[0].quad, map.nearestQuad(p));
    EXPECT_EQ(homes[0].distance, 0.0);
    EXPECT_GT(m.faceCentroid(homes[1].quad).x, 1.3);
    EXPECT_NEAR(homes[1].distance, 0.7, 1e-9);
    // Within 0.5 m only the own arm; the limit keeps the nearest.
    EXPECT_EQ(map.nearbyHomes(p, 0.5, 6).size(), 1u);
    EXPECT_EQ(map.nearbyHomes(p, 8.0, 1).size(), 1u);
    // On a grid (one part of M) a point beside it has one home however large the radius.
    const NavMesh g = grid(6);
    const BezierMap gridMap = makeMap(g, [](glm::dvec2 q) { return q; });
    const auto one = gridMap.nearbyHomes({-1.0, 2.3}, 50.0, 6);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].quad, gridMap.nearestQuad({-1.0, 2.3}));
}

}  // namespace
}  // namespace foldvr

namespace foldvr {
namespace {

// Points around and between the thin-wall corridors, on M and off it (walls, the air beyond the ends).
std::vector<glm::dvec2> pointsAroundCorridors() {
    std::vector<glm::dvec2> out;
    for (double x = -1.2; x <= 3.6; x += 0.37)
        for (double z = -1.3; z <= 12.4; z += 0.53) out.emplace_back(x, z);
    return out;
}

}  // namespace

// The searches beyond M (which quads a point blends, with which weights) are M's alone: found on one folding, they
// give every other folding of that M exactly its own mapFrom, from any home.
TEST(BezierMap, ABlendFoundOnOneFoldingMapsAnotherFoldingOfTheSameMExactly) {
    const NavMesh m = corridors();
    const BezierMap rigid = makeMap(m, [](glm::dvec2 p) { return glm::dvec2(0.6 * p.x - 0.8 * p.y + 3.0, 0.8 * p.x + 0.6 * p.y); });
    const BezierMap bent = makeMap(m, [](glm::dvec2 p) {
        if (p.x < 1.15) return p;
        const double k = (11.0 - p.y) / 11.0;
        return glm::dvec2(p.x + 0.4 * k, p.y + 0.1 * k * (p.x - 1.3));
    }, [](size_t e) { return glm::dvec2(0.03 * double(e % 3), -0.02 * double(e % 2)); });
    size_t offM = 0;
    for (const int home : {0, int(m.faceCount() / 2), int(m.faceCount() - 1)})
        for (const glm::dvec2 p : pointsAroundCorridors()) {
            const BezierMap::Blend blend = rigid.blendFrom(home, p);
            EXPECT_EQ(blend.nearest, bent.mapFromQuad(home, p));
            const glm::dvec2 a = bent.mapBlended(blend, p), b = bent.mapFrom(home, p);
            EXPECT_EQ(a.x, b.x) << p.x << " " << p.y << " from " << home;
            EXPECT_EQ(a.y, b.y) << p.x << " " << p.y << " from " << home;
            const glm::dvec2 c = rigid.mapBlended(blend, p), d = rigid.mapFrom(home, p);
            EXPECT_TRUE(c.x == d.x && c.y == d.y);
            if (!blend.terms.empty()) ++offM;
        }
    EXPECT_GT(offM, 100u);  // the points off M, where the blend is searched for, are most of them
}

}  // namespace foldvr
