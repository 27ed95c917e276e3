#pragma once
// Homes chosen per frame, the offline half (docs/method.md "Homes chosen per frame"): which homes a face gets. The
// per-frame half, which of them draws it, is the runtime's chooseHomes (foldvr/runtime/home_choice.h).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/runtime/render_parameters.h"

namespace foldvr {

class BezierMap;
class QuadMesh;

// At most this many nearby homes per face: a face in an open hall crossed by many paths is otherwise copied once
// per path within reach. Three: the arms of a junction, the commonest place where parts of M meet near a face
// (on a path gallery six made 27 % more copies and changed two of 72 frames by a few thousand pixels).
inline constexpr size_t kMaxNearbyHomes = 3;
// Metres: two homes whose quads' rigid frames put a face this close draw it alike, and one copy does. A centimetre
// is a few pixels at arm's length in a 90 degree view of 1280 pixels.
inline constexpr double kSameHomeTolerance = 0.01;

// How far from a face its homes are sought: where the fog ends (a copy homed farther off M is all fog wherever
// the user is), or the draw radius without fog; 0 (none sought) with parameters.homesPerFrame off.
double homeSearchRadius(const QuadMesh& navmesh, const RenderParameters& parameters);

// Appends to `homes` (a face's fixed homes, the nearest first) each of `candidates` (quads near the face's
// centroid c, BezierMap::nearbyHomes of c or of a point near it), first moved to c's own nearby home on its part
// of M (BezierMap::descendToward), unless it is already there or its quad's rigid frame puts c within
// kSameHomeTolerance of where an earlier home's does (M folded without a bend between them: the identity folding
// adds none).
void addHomesThatPlaceElsewhere(const BezierMap& map, glm::dvec2 c, const std::vector<int>& candidates, std::vector<int>& homes);
// Its two halves: the candidates moved to c's nearby homes (M's alone, so the foldings of one M share them), and
// those of them kept (what the folding's frames decide).
std::vector<int> descendedCandidates(const BezierMap& map, glm::dvec2 c, const std::vector<int>& candidates);
void addHomesPlacedElsewhere(const BezierMap& map, glm::dvec2 c, const std::vector<int>& descended, std::vector<int>& homes);

// The nearby homes of many points, found once per top-view cell of `cellSize` metres instead of once per point:
// BezierMap::nearbyHomes of the cell's centre within `radius` plus half the cell's diagonal, at most
// kMaxNearbyHomes. A point's own are those moved to it by addHomesThatPlaceElsewhere (its descent). Not thinned by
// the redirected scene's region rule (thin walls): for geometry metres off M a region spans every part of M within
// twice that distance, the other arm of a U included, and thinning dropped the copies that close the tears where a
// folding bends the arms apart (docs/method.md "Homes chosen per frame").
class NearbyHomeCells {
public:
    // `parallel(n, fn)` runs fn(k) for every k in [0, n), on as many threads as it likes (fn writes slot k only).
    using ParallelFor = std::function<void(size_t, const std::function<void(size_t)>&)>;
    NearbyHomeCells() = default;
    NearbyHomeCells(const BezierMap& map, const std::vector<glm::dvec2>& points, double radius, double cellSize,
                    const ParallelFor& parallel);
    // The homes of p's cell (empty for a cell that held none of the points).
    const std::vector<int>& at(glm::dvec2 p) const;

private:
    std::int64_t keyOf(glm::dvec2 p) const;
    double cellSize_ = 1.0;
    std::vector<std::int64_t> keys_;      // ascending
    std::vector<std::vector<int>> homes_;  // per key
};

}  // namespace foldvr
