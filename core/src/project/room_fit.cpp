#include "foldvr/core/project/room_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"

namespace foldvr {

RoomFit estimateRoomFit(double navmeshArea, double navmeshBoundaryLength, const PhysicalSpace& space,
                        const EvaluationParameters& thresholds) {
    RoomFit fit;
    fit.navmeshArea = navmeshArea;
    fit.spaceArea = space.area();
    fit.uniformShrinkGain = fit.spaceArea > 0.0 ? std::sqrt(navmeshArea / fit.spaceArea) : 0.0;
    fit.meanWidth = navmeshBoundaryLength > 0.0 ? 2.0 * navmeshArea / navmeshBoundaryLength : 0.0;
    const double side = std::min(space.width, space.depth);
    fit.shrinks = fit.uniformShrinkGain > thresholds.gainHigh && fit.meanWidth >= 0.5 * side;
    // r / (r - w/2) <= high and r / (r + w/2) >= low give w <= 2 r c with c the smaller of 1 - 1/high and
    // 1/low - 1; with r = (s - w) / 2 that is w <= c s / (1 + c).
    const double c = std::max(0.0, std::min(1.0 - 1.0 / thresholds.gainHigh, 1.0 / thresholds.gainLow - 1.0));
    fit.widestPathForTurns = c * side / (1.0 + c);
    fit.longestQuadForTurns = pathQuadLengthLimit(fit.meanWidth, side);
    return fit;
}

RoomFit estimateRoomFit(const RawPolygonMesh& mesh, const PhysicalSpace& space, const EvaluationParameters& thresholds) {
    double area = 0.0, boundary = 0.0;
    std::map<std::pair<int, int>, int> uses;
    const auto valid = [&](int v) { return v >= 0 && size_t(v) < mesh.vertices.size(); };
    for (const std::vector<int>& face : mesh.faces) {
        double twiceArea = 0.0;
        for (size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (!valid(a) || !valid(b)) continue;
            twiceArea += mesh.vertices[size_t(a)].x * mesh.vertices[size_t(b)].z - mesh.vertices[size_t(b)].x * mesh.vertices[size_t(a)].z;
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
        area += 0.5 * std::abs(twiceArea);
    }
    std::vector<double> edges;
    edges.reserve(uses.size());
    for (const auto& [edge, count] : uses) {
        const glm::dvec3 d = mesh.vertices[size_t(edge.second)] - mesh.vertices[size_t(edge.first)];
        edges.push_back(std::hypot(d.x, d.z));
        if (count == 1) boundary += edges.back();
    }
    RoomFit fit = estimateRoomFit(area, boundary, space, thresholds);
    fit.medianQuadEdge = median(std::move(edges));
    return fit;
}

RoomFit estimateRoomFit(const NavMesh& mesh, const PhysicalSpace& space, const EvaluationParameters& thresholds) {
    return estimateRoomFit(mesh.toRaw(), space, thresholds);
}

std::string describeRoomFit(const RoomFit& fit, const EvaluationParameters& thresholds) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "M has %.1f m^2 (mean width %.2f m) for %.1f m^2 of P: folded without overlap every step would "
                  "have a gain of %.2f (sqrt of the area ratio); paths up to %.2f m wide can U-turn in this room with "
                  "gains in [%.2f, %.2f]",
                  fit.navmeshArea, fit.meanWidth, fit.spaceArea, fit.uniformShrinkGain, fit.widestPathForTurns,
                  thresholds.gainLow, thresholds.gainHigh);
    std::string text = line;
    if (fit.shrinks) {
        text += ". This is a floor, not paths: it can only be shrunk into P. Draw paths (foldvr navmesh --paths) or "
                "use a larger room to walk it at gain ~1";
    } else if (fit.uniformShrinkGain > thresholds.gainHigh) {
        text += ". These are paths: folded with overlaps in P (fold.keep_walking_length) they keep more of their "
                "length than a shrink";
        if (fit.medianQuadEdge > fit.longestQuadForTurns) {
            char hint[320];
            std::snprintf(hint, sizeof hint,
                          ". Their quads (median edge %.2f m) are long for this room's turns: at most %.2f m lets a "
                          "quarter turn span four of them; longer ones kink the paths and lose walking length "
                          "(foldvr navmesh --paths splits them for the room)",
                          fit.medianQuadEdge, fit.longestQuadForTurns);
            text += hint;
        }
    } else {
        text += ". M fits P without shrinking";
    }
    return text;
}

}  // namespace foldvr
