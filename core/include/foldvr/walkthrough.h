#pragma once
// Walking the folded scene (METHOD.md "Tracking", issue 5): the user's physical position is mapped back to a
// virtual one through the quad of M' they are in, followed from frame to frame across neighbouring quads (where M'
// overlaps itself the inverse is ambiguous, so the previous quad decides); and walkthroughs along M that give, per
// frame, the virtual pose and the physical pose.
#include <vector>

#include <glm/vec2.hpp>

namespace foldvr {

class BezierMap;
class NavMesh;

class Tracker {
public:
    // `map` gives M' (its per-quad folded nets); both must outlive the tracker.
    Tracker(const NavMesh& navmesh, const BezierMap& map, int startQuad = 0);

    struct Result {
        int quad = -1;                 // the quad of M the user is in
        glm::dvec2 virtualPosition{0}; // top view
        bool onMesh = false;           // false: the physical point is outside every nearby quad of M' (clamped)
    };
    // The virtual position of a physical top-view point, searching the current quad, then its neighbours ring by
    // ring (up to kSearchRings), and only then every quad.
    Result update(glm::dvec2 physical);
    int currentQuad() const { return quad_; }
    void reset(int quad) { quad_ = quad; }

    // Inverse of the map within one quad: the (s, t) of `physical` on quad f's folded patch (Newton from the
    // inverse bilinear of its folded corners); true when inside [0, 1]^2 within kInsideTolerance.
    bool invertInQuad(int quad, glm::dvec2 physical, glm::dvec2& st) const;

    static constexpr int kSearchRings = 2;             // neighbours of neighbours: one frame never skips more
    static constexpr double kInsideTolerance = 1e-6;   // in (s, t): points on shared edges belong to both quads

private:
    const NavMesh& navmesh_;
    const BezierMap& map_;
    int quad_;
};

struct WalkFrame {
    double time = 0.0;            // seconds from the start
    glm::dvec2 virtualPosition{0};
    double virtualYawDegrees = 0; // camera.h convention: yaw 0 looks along -Z, counter-clockwise seen from above
    glm::dvec2 physicalPosition{0};
    double physicalYawDegrees = 0;
    int quad = -1;                // the quad of M under the virtual position
};

// A path that visits every quad of M: the Euler tour of a depth-first spanning tree of face adjacency from quad 0
// (consecutive quads share an edge), as points: quad centroids joined through the midpoints of shared edges.
std::vector<glm::dvec2> coveringPath(const NavMesh& navmesh);

// Walks `path` (virtual top-view points) at `speed` m/s, sampled at `frameRate`: the virtual pose and the physical
// pose (the map of the virtual position; the heading is the direction of motion in each space).
std::vector<WalkFrame> walkPath(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& path,
                                double speed, double frameRate);

}  // namespace foldvr
