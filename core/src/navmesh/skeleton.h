#pragma once
// Skeletons of binary images (OpenCV thinning), shared by the path-network generator and the middle walk. Internal
// to core: includes OpenCV, so only the .cpp files that need it include this.
#include <opencv2/core.hpp>

#include <glm/vec2.hpp>

namespace foldvr {
class NavMesh;
}

namespace foldvr::skeleton {

inline const cv::Point kNeighbours[8] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};

// Branches leaving a skeleton pixel: the 0 -> 1 transitions around it (the crossing number). Counting neighbours
// instead would take the corner pixel of a thinned staircase, which has three neighbours, for a junction.
int branchesAt(const cv::Mat& skeleton, cv::Point p);

// Removes the branches that run from an end point to a junction in less than `minLength` pixels, until none is
// left (a removed spur can leave a shorter one behind at the same junction). A branch from end to end is the
// whole skeleton of a corridor and is kept. The image (CV_8U, 0 or not) needs a zero border. Returns the count.
size_t pruneSpurs(cv::Mat& skeleton, double minLength);

// M rasterised at a quarter of its median quad edge (a zero border of two pixels), thinned (Zhang-Suen) and pruned
// of spurs shorter than M's mean width (2 area / boundary length), which are the thinning's corner artefacts: the
// middle of M's paths, shared by the middle walk and the skeleton folding.
struct MeshSkeleton {
    cv::Mat mask;       // CV_8U, M's quads 255
    cv::Mat thin;       // CV_8U, the pruned skeleton 255
    double pixel = 0.0; // metres
    glm::dvec2 origin{0.0};
    glm::dvec2 centre(cv::Point p) const { return origin + pixel * glm::dvec2(p.x, p.y); }
};
MeshSkeleton meshSkeleton(const NavMesh& mesh);

}  // namespace foldvr::skeleton
