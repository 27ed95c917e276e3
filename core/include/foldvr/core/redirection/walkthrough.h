#pragma once
// Walking the folded scene (docs/method.md "Tracking"): the user's physical position is mapped back to a
// virtual one through the quad of M' they are in, followed from frame to frame across neighbouring quads (where M'
// overlaps itself the inverse is ambiguous, so the previous quad decides); and walkthroughs along M that give, per
// frame, the virtual pose and the physical pose.
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/runtime/tracker.h"  // Tracker (runtime)

namespace foldvr {

class BezierMap;
class NavMesh;

struct WalkFrame {
    double time = 0.0;            // seconds from the start
    glm::dvec2 virtualPosition{0};
    double virtualYawDegrees = 0; // camera.h convention: yaw 0 looks along -Z, counter-clockwise seen from above
    glm::dvec2 physicalPosition{0};
    double physicalYawDegrees = 0;
    int quad = -1;                // the quad of M under the virtual position
    WalkingDirection walking;     // the physical steps so far (the rigid view turns the view along them)
};

// A path that visits every quad of M: the Euler tour of a depth-first spanning tree of face adjacency from quad 0
// (consecutive quads share an edge), as points: quad centroids joined through the midpoints of shared edges.
std::vector<glm::dvec2> coveringPath(const NavMesh& navmesh);

// Walks `path` (virtual top-view points) at `speed` m/s, sampled at `frameRate`: the virtual pose and the physical
// pose (the map of the virtual position; the heading is the direction of motion in each space).
std::vector<WalkFrame> walkPath(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& path,
                                double speed, double frameRate);

}  // namespace foldvr
