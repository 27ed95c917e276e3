// M's skeleton as a graph (skeleton_graph.h): traced from the thinned raster of skeleton.h.
#include "skeleton_graph.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "skeleton.h"

namespace foldvr {
namespace {

struct Trace {
    int fromNode = 0, toNode = 0;
    std::vector<cv::Point> pixels;  // the chain between the two nodes, neither node's pixels
};

// Every chain between node pixels, each once: from each node pixel along unvisited chain pixels (an edge neighbour
// before a diagonal one, which could skip a pixel) until another node pixel is next to it.
std::vector<Trace> traceChains(const cv::Mat& thin, const cv::Mat& nodeLabel) {
    std::vector<Trace> out;
    cv::Mat visited = cv::Mat::zeros(thin.size(), CV_8U);
    const auto isChain = [&](cv::Point q) { return thin.at<uchar>(q) && nodeLabel.at<int>(q) == 0; };
    for (int y = 1; y + 1 < thin.rows; ++y)
        for (int x = 1; x + 1 < thin.cols; ++x) {
            const int start = nodeLabel.at<int>(y, x);
            if (start == 0) continue;
            for (const cv::Point& d : skeleton::kNeighbours) {
                const cv::Point first = cv::Point(x, y) + d;
                if (!isChain(first) || visited.at<uchar>(first)) continue;
                Trace t;
                t.fromNode = start - 1;
                t.toNode = -1;
                visited.at<uchar>(first) = 1;
                t.pixels.push_back(first);
                for (cv::Point at = first;;) {
                    int endNode = -1;
                    cv::Point next(-1, -1);
                    for (const cv::Point& e : skeleton::kNeighbours) {
                        const cv::Point q = at + e;
                        const int label = nodeLabel.at<int>(q);
                        // Back into the start node only once the chain has left it (a loop closed on one node).
                        if (label != 0 && (label != start || t.pixels.size() >= 3)) endNode = label - 1;
                        if (isChain(q) && !visited.at<uchar>(q) && (next.x < 0 || e.x == 0 || e.y == 0)) next = q;
                    }
                    if (endNode >= 0 && (next.x < 0 || t.pixels.size() >= 2)) {
                        t.toNode = endNode;
                        break;
                    }
                    if (next.x < 0) break;
                    visited.at<uchar>(next) = 1;
                    t.pixels.push_back(next);
                    at = next;
                }
                if (t.toNode >= 0) out.push_back(std::move(t));
            }
        }
    return out;
}

// Moving average over `radius` points on each side, the ends kept.
std::vector<glm::dvec2> smoothed(const std::vector<glm::dvec2>& p, int radius) {
    std::vector<glm::dvec2> out = p;
    for (size_t i = 1; i + 1 < p.size(); ++i) {
        const int r = std::min({radius, int(i), int(p.size() - 1 - i)});
        glm::dvec2 sum(0.0);
        for (int k = -r; k <= r; ++k) sum += p[size_t(int(i) + k)];
        out[i] = sum / double(2 * r + 1);
    }
    return out;
}

// Points evenly spaced by arc length, about `step` apart, the ends kept.
std::vector<glm::dvec2> resampled(const std::vector<glm::dvec2>& p, double step, double& actualStep) {
    std::vector<double> along{0.0};
    for (size_t i = 1; i < p.size(); ++i) along.push_back(along.back() + glm::length(p[i] - p[i - 1]));
    const double total = along.back();
    const int pieces = std::max(1, int(std::lround(total / step)));
    actualStep = total / pieces;
    std::vector<glm::dvec2> out{p.front()};
    size_t k = 1;
    for (int i = 1; i < pieces; ++i) {
        const double s = actualStep * i;
        while (k + 1 < p.size() && along[k] < s) ++k;
        const double span = along[k] - along[k - 1];
        const double u = span > 0.0 ? (s - along[k - 1]) / span : 0.0;
        out.push_back(glm::mix(p[k - 1], p[k], u));
    }
    out.push_back(p.back());
    return out;
}

}  // namespace

double SkeletonGraph::length() const {
    double total = 0.0;
    for (const Edge& e : edges) total += e.step * double(e.points.size() - 1);
    return total;
}

SkeletonGraph skeletonGraph(const skeleton::MeshSkeleton& sk, double step) {
    SkeletonGraph graph;
    if (sk.thin.empty() || cv::countNonZero(sk.thin) == 0) return graph;
    cv::Mat distance;
    cv::distanceTransform(sk.mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const auto halfWidthAt = [&](glm::dvec2 p) {
        const int x = std::clamp(int(std::lround((p.x - sk.origin.x) / sk.pixel)), 0, distance.cols - 1);
        const int y = std::clamp(int(std::lround((p.y - sk.origin.y) / sk.pixel)), 0, distance.rows - 1);
        return double(distance.at<float>(y, x)) * sk.pixel;
    };
    cv::Mat nodePixels = cv::Mat::zeros(sk.thin.size(), CV_8U);
    cv::Point firstPixel(-1, -1);
    for (int y = 1; y + 1 < sk.thin.rows; ++y)
        for (int x = 1; x + 1 < sk.thin.cols; ++x) {
            if (!sk.thin.at<uchar>(y, x)) continue;
            if (firstPixel.x < 0) firstPixel = {x, y};
            if (skeleton::branchesAt(sk.thin, {x, y}) != 2) nodePixels.at<uchar>(y, x) = 255;
        }
    if (cv::countNonZero(nodePixels) == 0) nodePixels.at<uchar>(firstPixel) = 255;  // one closed loop
    cv::Mat label;
    const int labels = cv::connectedComponents(nodePixels, label, 8, CV_32S);
    graph.nodes.resize(size_t(labels - 1));
    std::vector<int> count(graph.nodes.size(), 0);
    for (int y = 0; y < label.rows; ++y)
        for (int x = 0; x < label.cols; ++x)
            if (const int l = label.at<int>(y, x); l > 0) {
                graph.nodes[size_t(l - 1)].position += sk.centre({x, y});
                ++count[size_t(l - 1)];
            }
    for (size_t n = 0; n < graph.nodes.size(); ++n) {
        graph.nodes[n].position /= double(count[n]);
        graph.nodes[n].halfWidth = halfWidthAt(graph.nodes[n].position);
    }
    // About a metre of smoothing on each side (the thinning's staircase is not the path).
    const int smoothing = std::max(1, int(std::lround(1.0 / sk.pixel)));
    for (const Trace& t : traceChains(sk.thin, label)) {
        std::vector<glm::dvec2> points{graph.nodes[size_t(t.fromNode)].position};
        for (const cv::Point& p : t.pixels) points.push_back(sk.centre(p));
        points.push_back(graph.nodes[size_t(t.toNode)].position);
        SkeletonGraph::Edge e;
        e.from = t.fromNode;
        e.to = t.toNode;
        e.points = resampled(smoothed(points, smoothing), step, e.step);
        // The least within half a metre: the distance transform steps where the floor's outline does, and a strip
        // as wide as the floor is only where the floor is at least that wide around it.
        std::vector<double> raw;
        for (const glm::dvec2& p : e.points) raw.push_back(halfWidthAt(p));
        const int window = std::max(1, int(std::lround(0.5 / std::max(e.step, 1e-6))));
        for (size_t k = 0; k < raw.size(); ++k) {
            double least = raw[k];
            for (int d = -window; d <= window; ++d) {
                const long j = long(k) + d;
                if (j >= 0 && j < long(raw.size())) least = std::min(least, raw[size_t(j)]);
            }
            e.halfWidth.push_back(least);
        }
        ++graph.nodes[size_t(e.from)].degree;
        ++graph.nodes[size_t(e.to)].degree;
        graph.edges.push_back(std::move(e));
    }
    return graph;
}

}  // namespace foldvr
