#pragma once
// A visitor in the loop (docs/method.md "The steered walk"): walkPath (walkthrough.h) puts the visitor on the route
// and derives the physical pose from the map, so at a crease of the folding their body turns at once, as no one can.
// Here the visitor walks the room instead: each frame they turn their head and body toward a point of the route a
// little ahead, as they see it in the view (the rigid view's camera, or the mapped scene in P), at most as fast as a
// walker turns, and step forward, slower the farther that point lies off the middle of the view. The runtime's
// Tracker maps each physical step back onto M, holding them on their layer off M', so the virtual pose is what an
// engine's tracker gives, and the crab is the view's angle off the way the visitor really moves in the scene.
#include <functional>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/project/parameters.h"
#include "foldvr/core/redirection/walkthrough.h"

namespace foldvr {

struct SteeringParameters {
    // Metres along the route: the point the visitor walks toward, about half a second ahead at a walking speed
    // (pure pursuit: shorter follows the route's corners more tightly, longer cuts them).
    double lookAheadMetres = 0.6;
    // How fast a walker turns head and body together: a 90-degree turn within one step of about half a second.
    double maxTurnDegreesPerSecond = 180.0;
};

// Where the visitor sees a virtual point, as the yaw (camera.h convention, degrees) of their view: the rigid view's
// camera yaw for the head's physical yaw. Empty: the mapped rendering, whose view is the physical one (the point is
// seen where the folding maps it).
using ViewYawFunction = std::function<double(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees, const WalkingDirection&)>;

// The steered walk of `route` (virtual top-view points) at `speed` m/s, sampled at `frameRate`, from the route's
// start facing along it. Per frame: the virtual pose (its yaw the direction of the last virtual step, the way the
// visitor moves in the scene), the head's physical pose, the quad and the walking memory. It ends when the visitor
// reaches the route's end, when they have not got a step farther along it for 20 s (lost), or after four times the
// route's own walking time.
std::vector<WalkFrame> steerAlong(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& route, double speed,
                                  double frameRate, const ViewYawFunction& viewYaw, const SteeringParameters& steering = {});

// What the steered walk gave the visitor: the translation gain (virtual over physical metres) of each metre walked
// in the room, and how far from the route they went.
struct SteeredWalkSummary {
    double physicalLength = 0.0, virtualLength = 0.0;  // metres walked in the room and in the scene
    double insideFraction = 0.0;  // of the physical length: its metres with a gain in [gainLow, gainHigh]
    double gainMedian = 0.0;      // of the metres' gains, weighted by length
    double offRouteMedian = 0.0, offRouteP90 = 0.0, offRouteMax = 0.0;  // metres from the virtual position to the route
    bool reachedEnd = false;      // the last frame is at the route's end, not where the walk's time ran out
};
SteeredWalkSummary summariseSteeredWalk(const std::vector<WalkFrame>& frames, const std::vector<glm::dvec2>& route,
                                        const EvaluationParameters& thresholds, const SteeringParameters& steering = {});

// The figures `fold` and `evaluate` give each folding: `route` walked steered with the rigid view (the default
// rendering) at the project's walking speed and frame rate, summarised.
SteeredWalkSummary steeredRigidViewWalk(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& route,
                                        const WalkParameters& walk, const EvaluationParameters& thresholds);

}  // namespace foldvr
