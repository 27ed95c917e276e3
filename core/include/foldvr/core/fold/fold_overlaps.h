#pragma once
// Where parts of M' overlap in P (docs/pipeline.md "Paths, not floors"): overlaps are how paths fold into a small room,
// and they are harmless while the two parts are farther apart along M than the draw radius, since they are then
// never drawn together. R* (safeRadius) is the largest draw radius at which no drawn quad overlaps another drawn
// quad: the smallest distance along M, centroid to centroid through edge-adjacent quads as the draw radius is
// measured (geodesic_quads.h), between two quads of M' whose interiors overlap.
#include <limits>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

namespace foldvr {

class NavMesh;

struct FoldOverlaps {
    size_t overlappingPairs = 0;  // pairs of quads not sharing a vertex of M whose interiors overlap in P
    double safeRadius = std::numeric_limits<double>::infinity();  // R*, metres; infinite when nothing overlaps
    size_t nearOverlaps = 0;      // overlapping pairs closer along M than the radius asked about
    std::vector<std::pair<int, int>> near;  // those pairs (quad indices, first < second), for the top view
};

// `folded`: M' indexed like M's vertices. Quads sharing a vertex of M touch by construction and are skipped (an
// overlap between them is a fold-over, counted as a flipped quad). Overlap means an intersection of more than
// 1 mm^2 of the quads' triangles (0-2 split), so shared boundaries and round-off never count.
FoldOverlaps measureFoldOverlaps(const NavMesh& mesh, const std::vector<glm::dvec2>& folded, double radius);

}  // namespace foldvr
