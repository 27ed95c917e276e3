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

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace

RigidView::RigidView(const QuadMesh& mesh, const BezierMap& map) : map_(map) {
    FOLDVR_CHECK(map.quadCount() == mesh.quadCount(), "the rigid view's map is of its mesh");
    if (mesh.quadCount() > 0) radius_ = medianQuadDiagonal(mesh) / std::numbers::sqrt2;
}

RigidView::Moments RigidView::moments(int quad, glm::dvec2 u) const {
    FOLDVR_CHECK(quad >= 0 && size_t(quad) < map_.quadCount(), "the rigid view's quad is one of M's");
    // The disc's samples: its centre and kRings rings of 6 k points, at k / (kRings + 1) of the radius (the last
    // ring inside the disc, where the weights are small but not 0). A fixed pattern around u, so the fit moves
    // continuously with u wherever the map does.
    constexpr int kRings = 3;
    std::vector<FitPoint> points;
    points.reserve(1 + 3 * kRings * (kRings + 1));
    for (int ring = 0; ring <= kRings; ++ring) {
        const int count = ring == 0 ? 1 : 6 * ring;
        const double d = double(ring) / (kRings + 1), weight = (1.0 - d * d) * (1.0 - d * d);
        for (int k = 0; k < count; ++k) {
            const double angle = 2.0 * std::numbers::pi * (k + 0.5 * (ring % 2)) / count;
            const glm::dvec2 q = u + radius_ * d * glm::dvec2(std::cos(angle), std::sin(angle));
            // From the user's quad: a sample beyond a thin wall is mapped as the user's side of it (mapFrom).
            points.push_back({q, map_.mapFrom(quad, q), weight});
        }
    }
    Moments m;
    double total = 0.0;
    glm::dvec2 cv(0.0), cf(0.0);
    for (const FitPoint& p : points) total += p.weight, cv += p.weight * p.virtualPoint, cf += p.weight * p.foldedPoint;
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
