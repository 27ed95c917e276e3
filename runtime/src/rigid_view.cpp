#include "foldvr/runtime/rigid_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/quad_mesh.h"
#include "foldvr/runtime/tracker.h"

namespace foldvr {
namespace {

constexpr int kHops = 2;  // edge-or-diagonal hops from the user's quad corners (see rotationRadians)

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace

RigidView::RigidView(const QuadMesh& mesh, const BezierMap& map) : mesh_(mesh), folded_(mesh.vertexCount(), glm::dvec2(0.0)) {
    FOLDVR_CHECK(map.quadCount() == mesh.quadCount(), "the rigid view's map is of its mesh");
    // A folded net's corners (indices 0, 2, 8, 6) are M' at the quad's vertices 0..3.
    constexpr int kCornerOfNet[4] = {0, 2, 8, 6};
    for (size_t f = 0; f < mesh.quadCount(); ++f)
        for (int k = 0; k < 4; ++k) folded_[size_t(mesh.quad(int(f))[size_t(k)])] = map.netFolded(int(f)).p[size_t(kCornerOfNet[k])];
    if (mesh.quadCount() > 0) radius_ = medianQuadDiagonal(mesh);
    // The edges' midpoints and their folded images (the nets' points 1, 5, 7, 3 on edges 0-1, 1-2, 2-3, 3-0).
    constexpr int kMidOfNet[4] = {1, 5, 7, 3};
    edgesOf_.assign(mesh.vertexCount(), {});
    for (size_t f = 0; f < mesh.quadCount(); ++f)
        for (int k = 0; k < 4; ++k) {
            const int a = mesh.quad(int(f))[size_t(k)], b = mesh.quad(int(f))[size_t((k + 1) % 4)];
            bool seen = false;
            for (const EdgePoint& e : edgesOf_[size_t(a)]) seen |= e.other == b;
            if (seen) continue;
            const EdgePoint e{b, 0.5 * (mesh.vertex(a) + mesh.vertex(b)), map.netFolded(int(f)).p[size_t(kMidOfNet[k])]};
            edgesOf_[size_t(a)].push_back(e);
            edgesOf_[size_t(b)].push_back({a, e.virtualPoint, e.foldedPoint});
        }
}

void RigidView::neighbourhood(int quad, glm::dvec2 u, std::vector<FitPoint>& points) const {
    FOLDVR_CHECK(quad >= 0 && size_t(quad) < mesh_.quadCount(), "the rigid view's quad is one of M's");
    // The hop neighbourhood, breadth first (a handful of vertices: a sorted vector is the set).
    std::vector<int> near(mesh_.quad(quad).begin(), mesh_.quad(quad).end()), frontier = near;
    std::sort(near.begin(), near.end());
    for (int hop = 0; hop < kHops; ++hop) {
        std::vector<int> next;
        for (int v : frontier)
            for (int n : mesh_.vertexNeighbours(v))
                if (!std::binary_search(near.begin(), near.end(), n) && std::find(next.begin(), next.end(), n) == next.end()) next.push_back(n);
        near.insert(near.end(), next.begin(), next.end());
        std::sort(near.begin(), near.end());
        frontier = std::move(next);
    }
    // Its vertices, and the midpoints of the edges between them: the folded nets bend there too (the masses).
    points.clear();
    for (int v : near) {
        points.push_back({mesh_.vertex(v), folded_[size_t(v)], 0.0});
        for (const EdgePoint& e : edgesOf_[size_t(v)])
            if (e.other > v && std::binary_search(near.begin(), near.end(), e.other)) points.push_back({e.virtualPoint, e.foldedPoint, 0.0});
    }
    // Where quads are larger than the median (a junction's fan), widen the radius so that the nearest four vertices
    // (a quad's worth, a 2D neighbourhood) weigh: at 1.25 times the fourth's distance it weighs 0.13. The fourth
    // distance moves continuously with u, so the radius does too.
    std::vector<double> vertexDistance;
    for (int v : near) vertexDistance.push_back(glm::length(mesh_.vertex(v) - u));
    const size_t fourth = std::min<size_t>(3, vertexDistance.size() - 1);
    std::nth_element(vertexDistance.begin(), vertexDistance.begin() + std::ptrdiff_t(fourth), vertexDistance.end());
    const double radius = std::max(radius_, 1.25 * vertexDistance[fourth]);
    for (FitPoint& p : points) {
        const double d = glm::length(p.virtualPoint - u) / radius;
        if (d < 1.0) p.weight = (1.0 - d * d) * (1.0 - d * d);
    }
}

RigidView::Moments RigidView::moments(int quad, glm::dvec2 u) const {
    std::vector<FitPoint> points;
    neighbourhood(quad, u, points);
    Moments m;
    double total = 0.0;
    glm::dvec2 cv(0.0), cf(0.0);
    for (const FitPoint& p : points) total += p.weight, cv += p.weight * p.virtualPoint, cf += p.weight * p.foldedPoint;
    if (total <= 0.0) return m;  // unreachable: the nearest four vertices always weigh
    cv /= total, cf /= total;
    for (const FitPoint& p : points) {
        const glm::dvec2 a = p.virtualPoint - cv, b = p.foldedPoint - cf;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) m.cross[i][j] += p.weight * b[i] * a[j], m.spread[i][j] += p.weight * a[i] * a[j];
        m.sumCross += p.weight * cross(a, b);
        m.sumDot += p.weight * glm::dot(a, b);
    }
    return m;
}

namespace {

// Weighted 2D Procrustes, without reflection (bezier_map.cpp fits each quad's corners alike, unweighted): the angle
// of sum w (a . b, a x b).
double procrustesAngle(const RigidView::Moments& m) {
    return m.sumCross == 0.0 && m.sumDot == 0.0 ? 0.0 : std::atan2(m.sumCross, m.sumDot);
}

// The angle from v to A v, A = cross spread^-1 the linear fit (2x2 by hand); Procrustes' where the fit is singular
// or v is zero.
double walkingAngle(const RigidView::Moments& m, glm::dvec2 v) {
    const double (&s)[2][2] = m.spread;
    const double det = s[0][0] * s[1][1] - s[0][1] * s[1][0];
    if (!(std::abs(det) > 1e-12 * (s[0][0] * s[0][0] + s[1][1] * s[1][1] + s[0][1] * s[0][1] + s[1][0] * s[1][0])) || glm::length(v) == 0.0)
        return procrustesAngle(m);
    const glm::dvec2 spreadInverseV((s[1][1] * v.x - s[0][1] * v.y) / det, (-s[1][0] * v.x + s[0][0] * v.y) / det);
    const glm::dvec2 folded(m.cross[0][0] * spreadInverseV.x + m.cross[0][1] * spreadInverseV.y,
                            m.cross[1][0] * spreadInverseV.x + m.cross[1][1] * spreadInverseV.y);
    if (glm::length(folded) == 0.0) return procrustesAngle(m);
    return std::atan2(cross(v, folded), glm::dot(v, folded));
}

// The inverse rotation of a heading: the virtual heading whose folded image is the physical one.
double turnedBack(double physicalYawDegrees, double angle) {
    const glm::dvec2 h = headingOf(physicalYawDegrees);
    const double c = std::cos(angle), s = std::sin(angle);
    return yawOf({c * h.x + s * h.y, -s * h.x + c * h.y});
}

}  // namespace

double RigidView::rotationRadians(int quad, glm::dvec2 u) const { return procrustesAngle(moments(quad, u)); }

double RigidView::walkingRotationRadians(int quad, glm::dvec2 u, glm::dvec2 d) const { return walkingAngle(moments(quad, u), d); }

double RigidView::viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees) const {
    return turnedBack(physicalYawDegrees, rotationRadians(quad, virtualPosition));
}

double RigidView::viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees,
                                 const WalkingDirection& walking) const {
    const Moments m = moments(quad, virtualPosition);
    const double procrustes = procrustesAngle(m), confidence = walking.confidence();
    if (confidence <= 0.0) return turnedBack(physicalYawDegrees, procrustes);
    const double along = walkingAngle(m, walking.weighted());
    // Blended on the circle, the shorter way: continuous as the confidence grows from 0.
    return turnedBack(physicalYawDegrees, procrustes + confidence * std::remainder(along - procrustes, 2.0 * std::numbers::pi));
}

}  // namespace foldvr
