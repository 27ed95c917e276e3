// Skeleton pruning (skeleton.h).
#include "skeleton.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "foldvr/core/navmesh/navmesh.h"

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

MeshSkeleton meshSkeleton(const NavMesh& mesh) {
    MeshSkeleton out;
    std::vector<double> edges;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto q = mesh.faceVertices(int(f));
        for (size_t k = 0; k < 4; ++k) edges.push_back(glm::length(mesh.vertex(q[k]) - mesh.vertex(q[(k + 1) % 4])));
    }
    if (edges.empty()) return out;
    std::nth_element(edges.begin(), edges.begin() + long(edges.size() / 2), edges.end());
    const double pixel = std::max(0.01, 0.25 * edges[edges.size() / 2]);
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    const glm::dvec2 origin = lo - 2.0 * pixel;  // a zero border of two pixels
    const int width = int(std::ceil((hi.x - origin.x) / pixel)) + 2, height = int(std::ceil((hi.y - origin.y) / pixel)) + 2;
    cv::Mat mask = cv::Mat::zeros(height, width, CV_8U);
    const auto toPixel = [&](glm::dvec2 p) { return cv::Point(int(std::lround((p.x - origin.x) / pixel)), int(std::lround((p.y - origin.y) / pixel))); };
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto q = mesh.faceVertices(int(f));
        const cv::Point corners[4] = {toPixel(mesh.vertex(q[0])), toPixel(mesh.vertex(q[1])), toPixel(mesh.vertex(q[2])), toPixel(mesh.vertex(q[3]))};
        cv::fillConvexPoly(mask, corners, 4, 255);
    }
    cv::Mat thin;
    cv::ximgproc::thinning(mask, thin, cv::ximgproc::THINNING_ZHANGSUEN);
    const double meanWidth = mesh.boundaryLength() > 0.0 ? 2.0 * mesh.walkableArea() / mesh.boundaryLength() : 0.0;
    pruneSpurs(thin, meanWidth / pixel);
    out.mask = mask;
    out.thin = thin;
    out.pixel = pixel;
    out.origin = origin;
    return out;
}

}  // namespace foldvr::skeleton
