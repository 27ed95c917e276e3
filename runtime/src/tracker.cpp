#include "foldvr/runtime/tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {

Tracker::Tracker(const QuadMesh& navmesh, const BezierMap& map, int startQuad) : navmesh_(navmesh), map_(map), quad_(startQuad) {
    // The sub-step: a quarter of the median folded quad's shorter diagonal, so one sub-step crosses at most into a
    // neighbour (or a corner's neighbour, ring 2) of the quad it starts in.
    std::vector<double> sizes;
    for (size_t f = 0; f < navmesh.quadCount(); ++f) {
        const BezierNet& net = map.netFolded(int(f));
        sizes.push_back(std::min(glm::length(net.p[8] - net.p[0]), glm::length(net.p[6] - net.p[2])));
        // The largest gain: virtual over folded length of the quad's sides and diagonals.
        const std::array<glm::dvec2, 4> folded = {net.p[0], net.p[2], net.p[8], net.p[6]};
        const std::array<glm::dvec2, 4> virt = navmesh.corners(int(f));
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) {
                const double physical = glm::length(folded[size_t(i)] - folded[size_t(j)]);
                if (physical > 1e-9) maxGain_ = std::max(maxGain_, glm::length(virt[size_t(i)] - virt[size_t(j)]) / physical);
            }
    }
    if (!sizes.empty()) {
        std::nth_element(sizes.begin(), sizes.begin() + long(sizes.size() / 2), sizes.end());
        if (sizes[sizes.size() / 2] > 0.0) subStep_ = 0.25 * sizes[sizes.size() / 2];
    }
}

bool Tracker::invertInQuad(int quad, glm::dvec2 physical, glm::dvec2& st, const glm::dvec2* guess) const {
    const BezierNet& net = map_.netFolded(quad);
    // The folded patch's corners start Newton close to the answer; the patch is near bilinear within one quad.
    const std::array<glm::dvec2, 4> corners = {net.p[0], net.p[2], net.p[8], net.p[6]};
    st = guess ? *guess : bezier::invertBilinear(corners, physical);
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

std::vector<int> Tracker::rings(int centre) const {
    std::vector<int> out{centre};
    size_t ringStart = 0;
    for (int depth = 0; depth < kSearchRings; ++depth) {
        const size_t ringEnd = out.size();
        for (size_t i = ringStart; i < ringEnd; ++i)
            for (int n : navmesh_.neighbours(out[i]))
                if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
        ringStart = ringEnd;
    }
    return out;
}

Tracker::Result Tracker::clampToRings(glm::dvec2 physical, const std::vector<int>& nearby) {
    // Held on the user's own layer: the closest point of the nearby folded patches, found per quad from the clamped
    // inverse (exact for points beyond an edge of a near-bilinear patch, a close upper bound near its corners).
    Result result;
    double best = std::numeric_limits<double>::infinity();
    for (int f : nearby) {
        glm::dvec2 st;
        invertInQuad(f, physical, st);
        st = glm::clamp(st, 0.0, 1.0);
        const double d = glm::length(bezier::evaluate(map_.netFolded(f), st) - physical);
        if (d < best) {
            best = d;
            result.quad = f;
            result.virtualPosition = bezier::bilinear(navmesh_.corners(f), st);
            st_ = st;
        }
    }
    quad_ = result.quad;
    haveST_ = result.quad >= 0;
    return result;
}

void Tracker::holdOnMesh(Result& result) const {
    double best = std::numeric_limits<double>::infinity();
    const glm::dvec2 p = result.virtualPosition;
    for (int f : rings(reportedQuad_)) {
        const glm::dvec2 onQuad = map_.closestPointOf(f, p);
        const double d = glm::length(onQuad - p);
        if (d < best) best = d, result.virtualPosition = onQuad, result.quad = f;
        if (d == 0.0) break;
    }
}

Tracker::Result Tracker::step(glm::dvec2 physical) {
    glm::dvec2 st;
    const std::vector<int> nearby = rings();
    for (int f : nearby)  // the previous quad wins where M' overlaps itself
        // In the current quad Newton starts from the last sub-step's (s, t), within a quarter quad of this one.
        if ((f == quad_ && haveST_ && invertInQuad(f, physical, st, &st_)) || invertInQuad(f, physical, st)) {
            quad_ = f;
            st_ = st;
            haveST_ = true;
            Result result;
            result.quad = f;
            result.virtualPosition = bezier::bilinear(navmesh_.corners(f), glm::clamp(st, 0.0, 1.0));
            result.onMesh = true;
            return result;
        }
    return clampToRings(physical, nearby);
}

void Tracker::faced(double virtualYaw) {
    if (placed_) walking_.faced(headingOf(virtualYaw));
}

Tracker::Result Tracker::update(glm::dvec2 physical) {
    if (!placed_) {
        // No previous position: the start quad's rings first, then every quad (the user is put on M once).
        placed_ = true;
        lastPhysical_ = physical;
        Result near = step(physical);
        reported_ = near.virtualPosition;
        reportedQuad_ = near.quad;
        if (near.onMesh) return near;
        glm::dvec2 st;
        for (int f = 0; f < int(navmesh_.quadCount()); ++f)
            if (invertInQuad(f, physical, st)) {
                quad_ = f;
                haveST_ = false;
                const Result placed = step(physical);
                reported_ = placed.virtualPosition;
                reportedQuad_ = placed.quad;
                return placed;
            }
        return near;
    }
    // Walk the step in sub-steps; the user stays on the layer they walk on.
    const glm::dvec2 from = lastPhysical_, virtualFrom = reported_;
    lastPhysical_ = physical;
    const double length = glm::length(physical - from);
    const int count = std::max(1, int(std::ceil(length / subStep_)));
    Result result;
    for (int k = 1; k <= count; ++k) result = step(from + (physical - from) * (double(k) / count));
    // Held off M', the closest point of the nearby patches can switch between patches, and stepping back on can
    // land away from it: the reported position moves at most length x the largest gain, so it never jumps; it
    // catches up with the inverse within a few steps.
    const glm::dvec2 target = result.virtualPosition;
    const glm::dvec2 move = target - reported_;
    const double allowed = length * maxGain_;
    if (glm::length(move) > allowed) {
        // The catch-up runs along the chord to the inverse, which cuts across a corner of M where the closest patch
        // switched sides: there it is held at the chord point's closest point of the quads around the last reported
        // one, on M; held that way, it may end up to a limit's length from the last position, so it is limited again
        // and put back on M once more (which moves it by a fraction of the limit: within the 5 cm the bound allows).
        const glm::dvec2 along = reported_ + move * (allowed / glm::length(move));
        result.virtualPosition = along;
        if (reportedQuad_ >= 0) {
            holdOnMesh(result);
            const glm::dvec2 fromLast = result.virtualPosition - reported_;
            if (glm::length(fromLast) > allowed) {
                result.virtualPosition = reported_ + fromLast * (allowed / glm::length(fromLast));
                holdOnMesh(result);
            }
        }
    }
    reported_ = result.virtualPosition;
    reportedQuad_ = result.quad;
    walking_.moved(reported_ - virtualFrom, physical - from);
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
