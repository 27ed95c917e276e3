#pragma once
// The translation gain a visitor feels on a walk (docs/pipeline.md "Metrics"; docs/method.md "Walking gain and R*"):
// a route through M cut into metres of virtual walking, each metre's gain its virtual length over the length of its
// image under the folding's map. Reported on the middle walk (along the middle of M, where visitors keep to) and on
// the covering walk (every quad, edges included: a strip of width w turned at radius r has gains 1 +- w / 2r there).
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/project/parameters.h"

namespace foldvr {

class BezierMap;
class NavMesh;

struct WalkGain {
    double virtualLength = 0.0, physicalLength = 0.0;  // metres of the route and of its image
    double insideFraction = 0.0;  // of the virtual length whose metre has a gain in [gainLow, gainHigh]
    double median = 0.0, p10 = 0.0, p90 = 0.0;  // of the per-metre gains, weighted by length
    // Per 100 m of the route: where its image turns by more than kCreaseDegrees beyond the route's own turn between
    // two steps 10 cm apart (docs/method.md "Creases"). A visitor walking straight in the room there slides sideways
    // in the scene until the rigid view has caught up. Meant for routes of short even steps (the middle walk's 5 cm).
    double creasesPer100m = 0.0;
};

// 15 degrees within 10 cm: a turn of 150 degrees per metre (radius 0.38 m), twice what the folded paths' bends turn a
// visitor on average, and one the rigid view's 0.3 m memory of the walking direction lags by nearly all of it.
inline constexpr double kCreaseDegrees = 15.0;

// `route`: virtual top-view points, consecutive ones joined by straight steps no longer than a metre.
WalkGain measureWalkGain(const BezierMap& map, const std::vector<glm::dvec2>& route, const EvaluationParameters& thresholds);

// The middle walk: M rasterised at a quarter of its median quad edge, thinned (OpenCV Zhang-Suen) to its
// skeleton, spurs shorter than M's mean width (2 area / boundary length) pruned as the thinning's corner artefacts,
// then walked depth-first from one end, so every skeleton pixel is visited and each branch walked at most twice
// (dead ends there and back; no walk back to the start at the end); then walked as a visitor walks it, not along
// the pixels' staircase: simplified to within half a pixel and averaged over a step (0.75 m), so corners become
// curves about a step long (points that would leave M stay on the simplified route). Points 5 cm apart.
std::vector<glm::dvec2> middleWalk(const NavMesh& mesh);
// The same depth-first walk of the skeleton's pixels, before it is walked as a visitor walks it: a staircase of
// 45-degree steps where the skeleton runs diagonally. The isometric folding's walking term takes each triangle's
// direction from its nearest step (docs/method.md "Which folding keeps walking length": directions from the
// middle walk itself were measured and not kept).
std::vector<glm::dvec2> skeletonWalk(const NavMesh& mesh);

}  // namespace foldvr
