#include "foldvr/core/redirection/home_candidates.h"

#include <algorithm>
#include <cmath>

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
    addHomesPlacedElsewhere(map, c, descendedCandidates(map, c, candidates), homes);
}

std::vector<int> descendedCandidates(const BezierMap& map, glm::dvec2 c, const std::vector<int>& candidates) {
    std::vector<int> out;
    out.reserve(candidates.size());
    for (const int candidate : candidates) out.push_back(map.descendToward(candidate, c));
    return out;
}

void addHomesPlacedElsewhere(const BezierMap& map, glm::dvec2 c, const std::vector<int>& descended, std::vector<int>& homes) {
    if (descended.empty()) return;
    std::vector<glm::dvec2> placed;
    for (const int h : homes) placed.push_back(map.frame(h).apply(c));
    for (const int h : descended) {
        if (std::find(homes.begin(), homes.end(), h) != homes.end()) continue;
        const glm::dvec2 at = map.frame(h).apply(c);
        if (std::any_of(placed.begin(), placed.end(), [&](glm::dvec2 e) { return glm::length(e - at) <= kSameHomeTolerance; })) continue;
        homes.push_back(h);
        placed.push_back(at);
    }
}

NearbyHomeCells::NearbyHomeCells(const BezierMap& map, const std::vector<glm::dvec2>& points, double radius, double cellSize,
                                 const ParallelFor& parallel)
    : cellSize_(cellSize) {
    for (const glm::dvec2& p : points) keys_.push_back(keyOf(p));
    std::sort(keys_.begin(), keys_.end());
    keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
    homes_.resize(keys_.size());
    parallel(keys_.size(), [&](size_t k) {
        const glm::dvec2 cell(double(keys_[k] >> 32), double(std::int32_t(keys_[k] & 0xffffffff)));
        const glm::dvec2 centre = cellSize_ * (cell + 0.5);
        for (const BezierMap::NearbyHome& h : map.nearbyHomes(centre, radius + cellSize_ * std::sqrt(0.5), kMaxNearbyHomes))
            homes_[k].push_back(h.quad);
    });
}

const std::vector<int>& NearbyHomeCells::at(glm::dvec2 p) const {
    static const std::vector<int> none;
    const std::int64_t key = keyOf(p);
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
    return it != keys_.end() && *it == key ? homes_[size_t(it - keys_.begin())] : none;
}

// Column in the high 32 bits, row in the low ones.
std::int64_t NearbyHomeCells::keyOf(glm::dvec2 p) const {
    const auto column = std::int64_t(std::floor(p.x / cellSize_)), row = std::int64_t(std::floor(p.y / cellSize_));
    return (column << 32) ^ (row & 0xffffffff);
}

}  // namespace foldvr
