#pragma once
// Tracking (docs/method.md "Tracking"): the user's physical position is mapped back to a virtual one through the
// quad of M' they are in, followed from frame to frame across neighbouring quads (where M' overlaps itself the
// inverse is ambiguous, so the previous quad decides). A physical step is walked in sub-steps shorter than half a
// quad, each searched among the current quad's neighbours only, so the virtual position moves continuously and
// never jumps to another layer of M'; off the edge of M' the user is held on their own layer, at the closest point
// of the quads around them, and the returned virtual position stays on M. Only the first update (after
// construction or reset) may search all of M. A physical step of d metres moves the returned virtual position by at
// most d times the map's largest quad gain (around an inner corner of M, where it is held on M, by up to twice that).
// Runtime library (glm and std only). One tracker per user; it is not shared between threads (the map and mesh it
// reads are).
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/runtime/walking_direction.h"

namespace foldvr {

class BezierMap;
class QuadMesh;

class Tracker {
public:
    // `map` gives M' (its per-quad folded nets); both must outlive the tracker.
    Tracker(const QuadMesh& navmesh, const BezierMap& map, int startQuad = 0);

    struct Result {
        int quad = -1;                 // the quad of M the user is in
        glm::dvec2 virtualPosition{0}; // top view
        bool onMesh = false;           // false: the physical point is outside every nearby quad of M' (clamped)
    };
    // The virtual position of a physical top-view point. The first call searches the start quad, its rings of
    // neighbours, and then every quad; later calls walk from the previous physical position (see above).
    Result update(glm::dvec2 physical);
    int currentQuad() const { return quad_; }
    // The virtual position the last update returned.
    glm::dvec2 currentVirtualPosition() const { return reported_; }
    // Which way the user walks: their virtual steps, weighted by the physical metres walked since (walking_direction.h).
    const WalkingDirection& walking() const { return walking_; }
    // The head's yaw at the last update pulled back into the scene (virtualYawDegrees below, as the tracked pose
    // gives it): before the first step (and after a jump) the walking direction starts along it
    // (WalkingDirection::faced).
    void faced(double virtualYaw);
    // Starts again at `quad` with no previous position (the next update may search all of M).
    void reset(int quad) {
        quad_ = quad;
        placed_ = false;
        haveST_ = false;
        reportedQuad_ = -1;
        walking_.reset();
    }

    // Inverse of the map within one quad: the (s, t) of `physical` on quad f's folded patch (Newton from `guess`,
    // or from the inverse bilinear of its folded corners when null); true when inside [0, 1]^2 within
    // kInsideTolerance. A strongly bent patch can cover a point twice: the guess keeps the root the user walks on.
    bool invertInQuad(int quad, glm::dvec2 physical, glm::dvec2& st, const glm::dvec2* guess = nullptr) const;

    static constexpr int kSearchRings = 2;             // neighbours of neighbours: a sub-step crossing a corner
    static constexpr double kInsideTolerance = 1e-6;   // in (s, t): points on shared edges belong to both quads

private:
    // The quads within kSearchRings of `centre` (the current one by default), nearest ring first (`centre` first).
    std::vector<int> rings() const { return rings(quad_); }
    std::vector<int> rings(int centre) const;
    // One sub-step to `physical`: the quad of the rings that holds it, else the closest point of the rings' patches.
    Result step(glm::dvec2 physical);
    Result clampToRings(glm::dvec2 physical, const std::vector<int>& nearby);
    // Moves result's virtual position to its closest point of the quads around the last reported one (M's top view).
    void holdOnMesh(Result& result) const;

    const QuadMesh& navmesh_;
    const BezierMap& map_;
    int quad_;
    bool placed_ = false;          // false until the first update: no previous position to walk from
    glm::dvec2 lastPhysical_{0.0};
    glm::dvec2 st_{0.0};           // the user's (s, t) in quad_ after the last sub-step, when haveST_
    bool haveST_ = false;
    glm::dvec2 reported_{0.0};     // the virtual position the last update returned
    int reportedQuad_ = -1;        // and its quad (the inverse's while it keeps up, else the one it is held on)
    double maxGain_ = 1.0;         // virtual / folded length, the largest over every quad's sides and diagonals
    double subStep_ = 0.25;        // metres: a quarter of the median physical quad size
    WalkingDirection walking_;
};

// Headings (camera.h convention: yaw 0 looks along -Z, counter-clockwise seen from above, degrees).
glm::dvec2 headingOf(double yawDegrees);
double yawOf(glm::dvec2 direction);
// The virtual heading of a user facing `physicalYawDegrees`: the physical direction pulled back through the map's
// local linear part at the virtual position (the physical one itself where that part is singular).
double virtualYawDegrees(const BezierMap& map, glm::dvec2 virtualPosition, double physicalYawDegrees);

}  // namespace foldvr
