#pragma once
// Skeletons of binary images (OpenCV thinning), shared by the path-network generator and the middle walk. Internal
// to core: includes OpenCV, so only the .cpp files that need it include this.
#include <opencv2/core.hpp>

namespace foldvr::skeleton {

inline const cv::Point kNeighbours[8] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};

// Branches leaving a skeleton pixel: the 0 -> 1 transitions around it (the crossing number). Counting neighbours
// instead would take the corner pixel of a thinned staircase, which has three neighbours, for a junction.
int branchesAt(const cv::Mat& skeleton, cv::Point p);

// Removes the branches that run from an end point to a junction in less than `minLength` pixels, until none is
// left (a removed spur can leave a shorter one behind at the same junction). A branch from end to end is the
// whole skeleton of a corridor and is kept. The image (CV_8U, 0 or not) needs a zero border. Returns the count.
size_t pruneSpurs(cv::Mat& skeleton, double minLength);

}  // namespace foldvr::skeleton
