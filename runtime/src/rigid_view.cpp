#include "foldvr/runtime/rigid_view.h"

#include <algorithm>
#include <cmath>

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
}

void RigidView::neighbourhood(int quad, glm::dvec2 u, std::vector<int>& near, std::vector<double>& weight) const {
    FOLDVR_CHECK(quad >= 0 && size_t(quad) < mesh_.quadCount(), "the rigid view's quad is one of M's");
    // The hop neighbourhood, breadth first (a handful of vertices: a sorted vector is the set).
    near.assign(mesh_.quad(quad).begin(), mesh_.quad(quad).end());
    std::vector<int> frontier = near;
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
    std::vector<double> distance(near.size());
    for (size_t i = 0; i < near.size(); ++i) distance[i] = glm::length(mesh_.vertex(near[i]) - u);
    // Where quads are larger than the median (a junction's fan), widen the radius so that the nearest four vertices
    // (a quad's worth, a 2D neighbourhood) weigh: at 1.25 times the fourth's distance it weighs 0.13. The fourth
    // distance moves continuously with u, so the radius does too.
    std::vector<double> sorted = distance;
    const size_t fourth = std::min<size_t>(3, sorted.size() - 1);
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(fourth), sorted.end());
    const double radius = std::max(radius_, 1.25 * sorted[fourth]);
    weight.assign(near.size(), 0.0);
    for (size_t i = 0; i < near.size(); ++i) {
        const double d = distance[i] / radius;
        if (d < 1.0) weight[i] = (1.0 - d * d) * (1.0 - d * d);
    }
}

double RigidView::rotationRadians(int quad, glm::dvec2 u) const {
    std::vector<int> near;
    std::vector<double> weight;
    neighbourhood(quad, u, near, weight);
    // Weighted 2D Procrustes, without reflection (bezier_map.cpp fits each quad's corners alike, unweighted).
    double total = 0.0;
    glm::dvec2 cv(0.0), cf(0.0);
    for (size_t i = 0; i < near.size(); ++i) total += weight[i], cv += weight[i] * mesh_.vertex(near[i]), cf += weight[i] * folded_[size_t(near[i])];
    if (total <= 0.0) return 0.0;  // unreachable: the nearest four vertices always weigh
    cv /= total, cf /= total;
    double sumCross = 0.0, sumDot = 0.0;
    for (size_t i = 0; i < near.size(); ++i) {
        const glm::dvec2 a = mesh_.vertex(near[i]) - cv, b = folded_[size_t(near[i])] - cf;
        sumCross += weight[i] * cross(a, b);
        sumDot += weight[i] * glm::dot(a, b);
    }
    return sumCross == 0.0 && sumDot == 0.0 ? 0.0 : std::atan2(sumCross, sumDot);
}

double RigidView::viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees) const {
    const glm::dvec2 h = headingOf(physicalYawDegrees);
    const double angle = rotationRadians(quad, virtualPosition);
    // The inverse rotation (the virtual heading whose folded image is the physical one).
    const double c = std::cos(angle), s = std::sin(angle);
    return yawOf({c * h.x + s * h.y, -s * h.x + c * h.y});
}

}  // namespace foldvr
