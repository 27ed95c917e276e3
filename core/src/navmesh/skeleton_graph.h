#pragma once
// The skeleton of M as a graph (docs/method.md "The skeleton folding"): nodes at its ends and junctions, edges the
// polylines between them, resampled at an even step, every point with M's half-width around it. Internal to core.
#include <vector>

#include <glm/vec2.hpp>

namespace foldvr {

namespace skeleton {
struct MeshSkeleton;
}

struct SkeletonGraph {
    struct Node {
        glm::dvec2 position{0.0};
        double halfWidth = 0.0;  // metres from the skeleton to M's boundary
        int degree = 0;          // edges ending here (a loop's edge counts twice)
        double squeeze = 1.0;    // the share of its strip's width a path keeps here (navmesh_aligned_paths.h)
    };
    struct Edge {
        int from = 0, to = 0;                // node indices (equal for a loop closed on one node)
        std::vector<glm::dvec2> points;      // from's position first, to's last, evenly spaced
        std::vector<double> halfWidth;       // per point
        std::vector<double> squeeze;         // per point, as Node::squeeze, or empty (all 1)
        double step = 0.0;                   // metres between consecutive points
    };
    std::vector<Node> nodes;
    std::vector<Edge> edges;
    double length() const;  // metres of skeleton
};

// M's skeleton (skeleton.h's meshSkeleton) traced into a graph: node pixels are those not on a simple chain (an end
// or a junction, by the crossing number), adjacent ones one node; the chains between them smoothed over a width of
// about one quad edge (the thinning's staircase is not the path) and resampled at about `step` metres. A skeleton
// that is one closed loop gets a node at its first pixel.
SkeletonGraph skeletonGraph(const skeleton::MeshSkeleton& raster, double step);

}  // namespace foldvr
