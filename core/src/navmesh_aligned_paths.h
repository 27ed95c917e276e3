#pragma once
// Quads that follow the paths (docs/method.md "Path networks"): along every edge of the floor's skeleton graph a
// strip two quads across, the quads about `quadLength` long; around every node where edges meet a fan of one quad
// per pair of neighbouring edges, sharing the strips' end vertices, so the mesh has no T-junction. Internal to core.
#include <string>

#include "foldvr/navmesh.h"
#include "skeleton_graph.h"

namespace foldvr {

// Returns false with `problem` set when the graph cannot be meshed so (edges shorter between two junctions than the
// junctions need, a fan quad that is not convex, strips that cross); the quads are counter-clockwise seen from +Y.
bool alignedPathQuads(const SkeletonGraph& graph, double width, double quadLength, double floorHeight,
                      RawPolygonMesh& mesh, std::string& problem);

}  // namespace foldvr
