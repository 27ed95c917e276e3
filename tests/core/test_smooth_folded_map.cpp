// The folded net without kinks (smooth_folded_map.h, docs/method.md "A map without kinks"): an affine folding is
// reproduced, a strip bent around an arc is walked without a turn at its quad edges and keeps its length, and a
// quad whose smoothed patch would fold over, or that the caller names, stays bilinear.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/fold/smooth_folded_map.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

std::vector<glm::dvec2> mapped(const NavMesh& mesh, glm::dvec2 (*f)(glm::dvec2)) {
    std::vector<glm::dvec2> out;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) out.push_back(f(mesh.vertex(int(v))));
    return out;
}

std::vector<glm::dvec2> halfway(const NavMesh& mesh, const std::vector<glm::dvec2>& folded) {
    std::vector<glm::dvec2> out;
    for (const InteriorEdge& e : mesh.interiorEdges()) out.push_back(0.5 * (folded[size_t(e.v0)] + folded[size_t(e.v1)]));
    return out;
}

// A strip 1.5 m wide of 0.375 m quads (four across, as a path network's) along x in [0, length], z in [-0.75, 0.75].
NavMesh pathStrip(double length) {
    test::MeshBuilder b;
    const double q = 0.375;
    for (int i = 0; i < int(std::lround(length / q)); ++i)
        for (int j = 0; j < 4; ++j) b.box(q * i, -0.75 + q * j, q * (i + 1), -0.75 + q * (j + 1));
    return b.build("strip");
}

// The strip bent around a circle of radius 2 m about (0, 2): x is the arc length along the middle (gain 1 there).
constexpr double kRadius = 2.0;
glm::dvec2 bent(glm::dvec2 p) {
    const double angle = p.x / kRadius, r = kRadius - p.y;
    return {r * std::sin(angle), kRadius - r * std::cos(angle)};
}

// The physical heading's largest change between 1 cm steps of a straight virtual walk along z = `lane`, and the
// walk's physical length.
struct Walked {
    double largestTurnDegrees = 0.0, physicalLength = 0.0;
};
Walked walkAlong(const BezierMap& map, double from, double to, double lane) {
    Walked w;
    glm::dvec2 previous = map.map({from, lane}), heading(0.0);
    for (double x = from + 0.01; x <= to + 1e-9; x += 0.01) {
        const glm::dvec2 p = map.map({x, lane});
        const glm::dvec2 h = glm::normalize(p - previous);
        if (glm::length(heading) > 0)
            w.largestTurnDegrees = std::max(w.largestTurnDegrees, std::acos(std::clamp(glm::dot(h, heading), -1.0, 1.0)) * 180.0 / M_PI);
        w.physicalLength += glm::length(p - previous);
        heading = h;
        previous = p;
    }
    return w;
}

TEST(SmoothFoldedNet, AnAffineFoldingIsReproducedExactly) {
    // Quads of unequal sizes, so the edge points and corners come from the non-uniform rule.
    test::MeshBuilder b;
    const double xs[] = {0, 0.4, 1.1, 1.5, 2.3, 2.6}, zs[] = {0, 0.5, 0.8, 1.6};
    for (int i = 0; i + 1 < 6; ++i)
        for (int j = 0; j + 1 < 4; ++j) b.box(xs[i], zs[j], xs[i + 1], zs[j + 1]);
    const NavMesh mesh = b.build("irregular");
    const auto affine = [](glm::dvec2 p) { return glm::dmat2(0.7, 0.4, -0.5, 0.9) * p + glm::dvec2(3.0, -1.0); };
    std::vector<glm::dvec2> folded;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) folded.push_back(affine(mesh.vertex(int(v))));
    const FoldedNetPoints net = smoothFoldedNet(mesh, folded);
    for (size_t v = 0; v < folded.size(); ++v) EXPECT_LT(glm::length(net.vertices[v] - folded[v]), 1e-12) << v;
    const std::vector<glm::dvec2> expected = halfway(mesh, folded);
    for (size_t e = 0; e < expected.size(); ++e) EXPECT_LT(glm::length(net.midpoints[e] - expected[e]), 1e-12) << e;
}

TEST(SmoothFoldedNet, AStripBentAroundAnArcIsWalkedWithoutATurnAtItsQuadEdgesAndKeepsItsLength) {
    const NavMesh mesh = pathStrip(6.0);
    const std::vector<glm::dvec2> folded = mapped(mesh, bent);
    const BezierMap bilinear(mesh.quadMesh(), folded, halfway(mesh, folded));
    const FoldedNetPoints net = smoothFoldedNet(mesh, folded);
    const BezierMap smooth(mesh.quadMesh(), net.vertices, net.midpoints);
    // In the middle of the strip's inner quads, over the middle 4 m (away from the ends' boundary rows).
    for (double lane : {-0.2, 0.0, 0.2}) {
        const Walked plain = walkAlong(bilinear, 1.0, 5.0, lane), smoothed = walkAlong(smooth, 1.0, 5.0, lane);
        // Bilinear quads turn the walk at each quad edge by the bend per quad, 0.375 m / 2 m = 10.7 degrees (less
        // along an edge line, where both quads' halves meet at half that).
        EXPECT_GT(plain.largestTurnDegrees, 4.0) << lane;
        EXPECT_LT(smoothed.largestTurnDegrees, 0.5) << lane;  // a 1 cm step of a 2 m circle turns by 0.29 degrees
        const double exact = 4.0 * (kRadius - lane) / kRadius;
        EXPECT_NEAR(smoothed.physicalLength / exact, 1.0, 0.002) << lane;
    }
    // The corners stay on M' (the correction of the B-spline's shrink), to a millimetre.
    for (size_t v = 0; v < folded.size(); ++v) EXPECT_LT(glm::length(net.vertices[v] - folded[v]), 1e-3) << v << " at " << mesh.vertex(int(v)).x << ", " << mesh.vertex(int(v)).y;
}

TEST(SmoothFoldedNet, AQuadWhoseSmoothedPatchWouldFoldOverAndAQuadTheCallerNamesStayBilinear) {
    // The strip folded back on itself over one quad column (a hairpin tighter than the quads): x beyond 1.5 m is
    // mirrored and pushed 0.05 m aside, so the quads at the fold are nearly flat in x.
    const NavMesh mesh = pathStrip(3.0);
    std::vector<glm::dvec2> folded;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec2 p = mesh.vertex(int(v));
        folded.push_back(p.x <= 1.5 ? p : glm::dvec2(1.5 + 0.05 * (p.x - 1.5), p.y));
    }
    const FoldedNetPoints net = smoothFoldedNet(mesh, folded);
    const BezierMap map(mesh.quadMesh(), net.vertices, net.midpoints);
    const BezierMap plain(mesh.quadMesh(), folded, halfway(mesh, folded));
    for (size_t f = 0; f < mesh.faceCount(); ++f)
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; j <= 8; ++j) {
                const glm::dvec2 st(i / 8.0, j / 8.0);
                const double area = glm::determinant(bezier::derivatives(map.netFolded(int(f)), st));
                const double reference = glm::determinant(bezier::derivatives(plain.netFolded(int(f)), st));
                EXPECT_GT(area * reference, 0.0) << "quad " << f << " folds over at " << st.x << ", " << st.y;
            }
    // Without the guard, the corrected B-spline would fold those quads over: some quad was reverted.
    size_t bilinearQuads = 0;
    for (size_t f = 0; f < mesh.faceCount(); ++f) bilinearQuads += map.netFolded(int(f)).p == plain.netFolded(int(f)).p;
    EXPECT_GT(bilinearQuads, 0u);
    EXPECT_LT(bilinearQuads, mesh.faceCount());

    // A quad the caller names is mapped bilinearly, whatever its patch.
    const NavMesh arc = pathStrip(6.0);
    const std::vector<glm::dvec2> arcFolded = mapped(arc, bent);
    const size_t named = 21;  // an inner quad of the strip's middle
    const FoldedNetPoints kept = smoothFoldedNet(arc, arcFolded, [&](const FoldedNetPoints&) { return std::vector<size_t>{named}; });
    const BezierMap keptMap(arc.quadMesh(), kept.vertices, kept.midpoints);
    const BezierMap arcPlain(arc.quadMesh(), arcFolded, halfway(arc, arcFolded));
    EXPECT_EQ(keptMap.netFolded(int(named)).p, arcPlain.netFolded(int(named)).p);
    const FoldedNetPoints free = smoothFoldedNet(arc, arcFolded);
    EXPECT_NE(BezierMap(arc.quadMesh(), free.vertices, free.midpoints).netFolded(int(named)).p, arcPlain.netFolded(int(named)).p);
}

TEST(SmoothFoldedNet, TheFoldingThatKeepsWalkingLengthMapsThroughItAndTheIsometricBaselineStaysBilinear) {
    const NavMesh mesh = test::halfMetreStrip(8.0);  // two rows of 0.5 m quads: the middle line's vertices are interior
    Project project;
    project.fold.keepWalkingLength = true;
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    project.space.width = project.space.depth = 3.0;
    project.space.centre = 0.5 * (lo + hi);
    const std::vector<double> sensitivity(mesh.interiorEdges().size(), 0.0);
    RecordingContext context;
    const auto fold = [&](const Project& p) {
        return runFoldStage(p, Scene{}, mesh, Atlas{}, FeatureMap{}, true, context, FoldMethod::Isometric, &sensitivity).withGuidance;
    };
    const FoldRun own = fold(project);
    ASSERT_TRUE(own.report.fitted) << own.report.problem;
    const std::vector<glm::dvec2> plain = halfway(mesh, own.folded.vertices);
    size_t smoothed = 0;
    for (size_t e = 0; e < plain.size(); ++e) smoothed += glm::length(own.report.positions[e] - plain[e]) > 1e-6;
    EXPECT_GT(smoothed, 0u) << "the net is the bilinear one";
    // The whole map stays in P: every point of every net (a patch lies in its net's convex hull).
    const BezierMap map(mesh.quadMesh(), own.folded.vertices, own.report.positions);
    for (size_t f = 0; f < mesh.faceCount(); ++f)
        for (const glm::dvec2& p : map.netFolded(int(f)).p) EXPECT_LE(project.space.distanceOutside(p), 1e-9);

    Project baseline = project;  // evaluate's isometric baseline: SAM's energy alone
    baseline.fold.walkingWeight = 0.0;
    baseline.fold.maxPairAngleChangeDegrees = 0.0;
    baseline.fold.bendingWeight = 0.0;
    const FoldRun sam = fold(baseline);
    EXPECT_EQ(sam.report.positions, halfway(mesh, sam.folded.vertices));
}

}  // namespace
}  // namespace foldvr
