#pragma once
// What to expect before folding (docs/pipeline.md "Paths, not floors"): whether M can be walked at gain ~1 in P, or
// only shrunk. A navigation mesh folded into P without overlap shrinks every step by about sqrt(area(P) / area(M)),
// so a visitor's translation gain (virtual / physical) is sqrt(area(M) / area(P)); only paths, which may overlap in P
// where they are far apart along M, can fold at gain 1.
#include <string>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/parameters.h"
#include "foldvr/core/project/physical_space.h"

namespace foldvr {

struct RoomFit {
    double navmeshArea = 0.0;        // m^2 of M
    double meanWidth = 0.0;          // 2 area / boundary length: w for a long strip of width w, ~side/2 for a floor
    double spaceArea = 0.0;          // m^2 of P
    double uniformShrinkGain = 0.0;  // sqrt(area(M) / area(P)): the gain of folding M into P without overlap
    // The widest path that can make a U-turn in P with both edges' gains inside the thresholds: a strip of width
    // w turned with its middle at radius r has gains r / (r - w/2) and r / (r + w/2) at its edges, and the
    // tightest U-turn P allows has r = (shorter side - w) / 2.
    double widestPathForTurns = 0.0;  // metres
    // M cannot be folded at gain ~1: it does not fit P at the upper threshold, and it is too wide to turn in P
    // (mean width at least half P's shorter side: a U-turn's inner edge then has radius (side - 2 w) / 2 <= 0).
    // Such a mesh is a floor, not paths, and can only be shrunk.
    bool shrinks = false;
    // The median edge of M's quads (0 where only the area and outline were given), and the longest quad along a
    // path of the mean width whose tightest turn in P spans four per quarter turn (pathQuadLengthLimit,
    // docs/method.md "Path networks"): paths of longer quads kink at their edges and lose walking length.
    double medianQuadEdge = 0.0;        // metres
    double longestQuadForTurns = 0.0;   // metres
};

RoomFit estimateRoomFit(double navmeshArea, double navmeshBoundaryLength, const PhysicalSpace& space,
                        const EvaluationParameters& thresholds);

// The same from a mesh being edited (not yet validated): top-view area by the shoelace formula, boundary = the
// edges used by one face.
RoomFit estimateRoomFit(const RawPolygonMesh& mesh, const PhysicalSpace& space, const EvaluationParameters& thresholds);

// The same for a validated navigation mesh (its area and boundary length).
RoomFit estimateRoomFit(const NavMesh& mesh, const PhysicalSpace& space, const EvaluationParameters& thresholds);

// One line for the designer: the areas, the gain a shrink gives, and (when it shrinks) what to do about it.
std::string describeRoomFit(const RoomFit& fit, const EvaluationParameters& thresholds);

}  // namespace foldvr
