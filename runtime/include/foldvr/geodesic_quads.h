#pragma once
// The quads drawn around the user (paper Sect. 3.4): those within a geodesic radius along M, so that parts of the
// folding that overlap in P never show through each other. Runtime library (glm and std only).
#include <vector>

#include <glm/vec2.hpp>

namespace foldvr {

class QuadMesh;

// Quads of M whose centroid lies within `radius` metres of `start` measured along M (shortest paths through
// face adjacency, centroid to centroid), starting from `startQuad`; ascending. The faces drawn around the user.
std::vector<int> quadsWithinGeodesicRadius(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius);

}  // namespace foldvr
