#include "foldvr/tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "foldvr/bezier_map.h"
#include "foldvr/quad_mesh.h"

namespace foldvr {

Tracker::Tracker(const QuadMesh& navmesh, const BezierMap& map, int startQuad) : navmesh_(navmesh), map_(map), quad_(startQuad) {}

bool Tracker::invertInQuad(int quad, glm::dvec2 physical, glm::dvec2& st) const {
    const BezierNet& net = map_.netFolded(quad);
    // The folded patch's corners start Newton close to the answer; the patch is near bilinear within one quad.
    const std::array<glm::dvec2, 4> corners = {net.p[0], net.p[2], net.p[8], net.p[6]};
    st = bezier::invertBilinear(corners, physical);
    for (int iteration = 0; iteration < 8; ++iteration) {
        const glm::dvec2 r = bezier::evaluate(net, st) - physical;
        const glm::dmat2 j = bezier::derivatives(net, st);
        if (std::abs(glm::determinant(j)) < 1e-18) break;
        st -= glm::inverse(j) * r;
        if (glm::length(r) < 1e-12) break;
    }
    return st.x >= -kInsideTolerance && st.y >= -kInsideTolerance && st.x <= 1 + kInsideTolerance && st.y <= 1 + kInsideTolerance &&
           glm::length(bezier::evaluate(net, st) - physical) < 1e-6;
}

Tracker::Result Tracker::update(glm::dvec2 physical) {
    Result result;
    glm::dvec2 st;
    auto found = [&](int f) {
        quad_ = f;
        result.quad = f;
        result.virtualPosition = bezier::bilinear(navmesh_.corners(f), glm::clamp(st, 0.0, 1.0));
        result.onMesh = true;
        return result;
    };
    // Breadth-first rings around the current quad: the previous quad wins where M' overlaps itself.
    std::vector<int> ring{quad_}, seen{quad_};
    for (int depth = 0; depth <= kSearchRings && !ring.empty(); ++depth) {
        for (int f : ring)
            if (invertInQuad(f, physical, st)) return found(f);
        std::vector<int> next;
        for (int f : ring)
            for (int n : navmesh_.neighbours(f))
                if (std::find(seen.begin(), seen.end(), n) == seen.end()) {
                    seen.push_back(n);
                    next.push_back(n);
                }
        ring = std::move(next);
    }
    for (int f = 0; f < int(navmesh_.quadCount()); ++f)
        if (invertInQuad(f, physical, st)) return found(f);
    // Off M': stay in the current quad, clamped to its border.
    invertInQuad(quad_, physical, st);
    result.quad = quad_;
    result.virtualPosition = bezier::bilinear(navmesh_.corners(quad_), glm::clamp(st, 0.0, 1.0));
    return result;
}

glm::dvec2 headingOf(double yawDegrees) {
    const double a = yawDegrees * (3.14159265358979323846 / 180.0);
    return {-std::sin(a), -std::cos(a)};
}

double yawOf(glm::dvec2 d) { return std::atan2(-d.x, -d.y) * (180.0 / 3.14159265358979323846); }

double virtualYawDegrees(const BezierMap& map, glm::dvec2 virtualPosition, double physicalYawDegrees) {
    const glm::dmat2 j = map.jacobian(virtualPosition);
    const double det = glm::determinant(j);
    const glm::dvec2 physical = headingOf(physicalYawDegrees);
    return yawOf(std::abs(det) > 1e-12 ? glm::inverse(j) * physical : physical);
}

}  // namespace foldvr
