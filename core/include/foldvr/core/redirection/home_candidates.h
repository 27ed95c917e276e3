#pragma once
// Homes chosen per frame, the offline half (docs/method.md "Homes chosen per frame"): which homes a face gets. The
// per-frame half, which of them draws it, is the runtime's chooseHomes (foldvr/runtime/home_choice.h).
#include <cstddef>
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

}  // namespace foldvr
