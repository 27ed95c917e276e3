#include "foldvr/core/redirection/home_candidates.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/geodesic_quads.h"

namespace foldvr {

double homeSearchRadius(const QuadMesh& navmesh, const RenderParameters& parameters) {
    if (!parameters.homesPerFrame) return 0.0;
    const FogBand fog = fogBand(navmesh, parameters.geodesicRadius, parameters.fogDistance);
    return fog.end > fog.start ? fog.end : parameters.geodesicRadius;
}

void addHomesThatPlaceElsewhere(const BezierMap& map, glm::dvec2 c, const std::vector<int>& candidates, std::vector<int>& homes) {
    if (candidates.empty()) return;
    std::vector<glm::dvec2> placed;
    for (const int h : homes) placed.push_back(map.frame(h).apply(c));
    for (const int candidate : candidates) {
        const int h = map.descendToward(candidate, c);
        if (std::find(homes.begin(), homes.end(), h) != homes.end()) continue;
        const glm::dvec2 at = map.frame(h).apply(c);
        if (std::any_of(placed.begin(), placed.end(), [&](glm::dvec2 e) { return glm::length(e - at) <= kSameHomeTolerance; })) continue;
        homes.push_back(h);
        placed.push_back(at);
    }
}

}  // namespace foldvr
