#pragma once
// Quads that follow the paths (docs/method.md "Path networks"): along every edge of the floor's skeleton graph a
// strip two quads across, the quads about `quadLength` long; around every node where edges meet a fan of one quad
// per pair of neighbouring edges, sharing the strips' end vertices, so the mesh has no T-junction. A strip is as wide
// as the path, or narrower where the floor is (down to half the width), times the graph's squeeze there (where the
// floor is narrower still). Internal to core.
#include <string>

#include "foldvr/core/navmesh/navmesh.h"
#include "skeleton_graph.h"

namespace foldvr {

struct AlignedPathOptions {
    // A skeleton from thinning stops about the floor's half-width short of a dead end's wall and curls there: go on
    // past it by up to half the width, and run its last two widths straight. Off for a path a designer drew.
    bool skeletonEnds = true;
};

// A strip's half-width where the floor leaves `floorHalfWidth` metres either side of the path: a quarter quad inside
// the floor, at most half the path's width and at least a quarter of it (before the graph's squeeze).
double stripHalfWidth(double floorHalfWidth, double width, double quadLength);
// Whether a floor narrower than `floorHalfWidth` would still narrow the strip (it is above its least half-width).
bool floorNarrowsTheStrip(double floorHalfWidth, double width, double quadLength);

// Returns false with `problem` set when the graph cannot be meshed so (edges shorter between two junctions than the
// junctions need, a fan quad that is not convex, strips that cross), and `where` (when given) at the quad or the
// edge concerned; the quads are counter-clockwise seen from +Y.
bool alignedPathQuads(const SkeletonGraph& graph, double width, double quadLength, double floorHeight,
                      RawPolygonMesh& mesh, std::string& problem, const AlignedPathOptions& options = {},
                      glm::dvec2* where = nullptr);

}  // namespace foldvr
