// Skeleton pruning (skeleton.h).
#include "skeleton.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace foldvr::skeleton {
namespace {

// The same neighbours in circular order.
const cv::Point kAround[8] = {{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};

}  // namespace

int branchesAt(const cv::Mat& skeleton, cv::Point p) {
    int n = 0;
    for (int i = 0; i < 8; ++i) n += !skeleton.at<uchar>(p + kAround[i]) && skeleton.at<uchar>(p + kAround[(i + 1) % 8]);
    return n;
}

size_t pruneSpurs(cv::Mat& skeleton, double minLength) {
    size_t pruned = 0;
    for (bool changed = true; changed;) {
        changed = false;
        std::vector<cv::Point> ends;
        for (int y = 1; y + 1 < skeleton.rows; ++y)
            for (int x = 1; x + 1 < skeleton.cols; ++x)
                if (skeleton.at<uchar>(y, x) && branchesAt(skeleton, {x, y}) == 1) ends.push_back({x, y});
        for (const cv::Point& end : ends) {
            if (!skeleton.at<uchar>(end)) continue;  // removed with an earlier spur
            std::vector<cv::Point> branch{end};
            double length = 0.0;
            bool reachedJunction = false;
            for (cv::Point at = end;;) {
                cv::Point next(-1, -1);
                for (const cv::Point& d : kNeighbours) {
                    const cv::Point q = at + d;
                    if (!skeleton.at<uchar>(q) || std::find(branch.begin(), branch.end(), q) != branch.end()) continue;
                    if (branchesAt(skeleton, q) >= 3) {
                        reachedJunction = true;
                        break;
                    }
                    // Prefer an edge neighbour: a diagonal step past one would skip a skeleton pixel.
                    if (next.x < 0 || (d.x == 0 || d.y == 0)) next = q;
                }
                if (reachedJunction || next.x < 0 || length >= minLength) break;
                length += (next - at).x != 0 && (next - at).y != 0 ? M_SQRT2 : 1.0;
                branch.push_back(next);
                at = next;
            }
            if (!reachedJunction || length >= minLength) continue;
            for (const cv::Point& p : branch) skeleton.at<uchar>(p) = 0;
            ++pruned;
            changed = true;
        }
    }
    return pruned;
}

}  // namespace foldvr::skeleton
