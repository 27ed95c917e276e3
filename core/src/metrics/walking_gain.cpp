// Walking gains on routes through M (walking_gain.h).
#include "foldvr/core/metrics/walking_gain.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "navmesh/skeleton.h"

namespace foldvr {
namespace {

struct Piece {
    double length, gain;  // virtual metres, virtual / physical
};

double weightedQuantile(std::vector<Piece> pieces, double q) {
    if (pieces.empty()) return 0.0;
    std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.gain < b.gain; });
    double total = 0.0;
    for (const Piece& p : pieces) total += p.length;
    double seen = 0.0;
    for (const Piece& p : pieces) {
        seen += p.length;
        if (seen >= q * total) return p.gain;
    }
    return pieces.back().gain;
}

// The skeleton's pixels walked depth-first from an end point (or, on a skeleton of loops only, its first pixel),
// the route entering and leaving every pixel.
std::vector<glm::dvec2> depthFirstRoute(const skeleton::MeshSkeleton& sk) {
    const cv::Mat& thin = sk.thin;
    const cv::Point start = [&] {
        cv::Point first(-1, -1);
        for (int y = 1; y + 1 < thin.rows; ++y)
            for (int x = 1; x + 1 < thin.cols; ++x) {
                if (!thin.at<uchar>(y, x)) continue;
                if (skeleton::branchesAt(thin, {x, y}) == 1) return cv::Point(x, y);
                if (first.x < 0) first = {x, y};
            }
        return first;
    }();
    std::vector<glm::dvec2> route;
    if (start.x < 0) return route;
    const auto centre = [&](cv::Point p) { return sk.centre(p); };
    cv::Mat seen = cv::Mat::zeros(thin.size(), CV_8U);
    std::vector<std::pair<cv::Point, int>> stack{{start, 0}};
    seen.at<uchar>(start) = 1;
    route.push_back(centre(start));
    size_t lastNew = 0;  // the route's index where the last unvisited pixel was reached
    while (!stack.empty()) {
        auto& [at, next] = stack.back();
        bool moved = false;
        while (next < 8) {
            const cv::Point q = at + skeleton::kNeighbours[next++];
            if (thin.at<uchar>(q) && !seen.at<uchar>(q)) {
                seen.at<uchar>(q) = 1;
                route.push_back(centre(q));
                lastNew = route.size() - 1;
                stack.push_back({q, 0});
                moved = true;
                break;
            }
        }
        if (moved) continue;
        stack.pop_back();
        if (!stack.empty()) route.push_back(centre(stack.back().first));  // walking back to the branch point
    }
    route.resize(lastNew + 1);  // no walk back to the start once everything is seen
    return route;
}

// The skeleton's pixel route as a visitor keeping to the middle walks it: not the thinning's staircase of 45-degree
// steps, but straight where it runs straight and round where it turns. Simplified to within half a pixel
// (cv::approxPolyDP: the staircase's steps go, the skeleton's course stays), resampled every kResampleMetres and
// averaged over a window one step long (kStepMetres), so a corner is walked as a curve about a step long, as people
// walk corners; but not across a turn back (a dead end, the end of a branch), which is walked to its end. A point
// the averaging would take off M keeps its place on the simplified route.
std::vector<glm::dvec2> walkedAsAVisitorWould(const NavMesh& mesh, const std::vector<glm::dvec2>& pixels, double pixel) {
    constexpr double kResampleMetres = 0.05;
    constexpr double kStepMetres = 0.75;  // a walking step at about 1.2 m/s
    if (pixels.size() < 3) return pixels;
    std::vector<cv::Point2f> in, simplified;  // approxPolyDP takes float or int points; float keeps 10 um at 100 m
    for (const glm::dvec2& p : pixels) in.emplace_back(float(p.x), float(p.y));
    cv::approxPolyDP(in, simplified, 0.5 * pixel, false);
    // Resampled, each point with the leg it is on: the route turns back at dead ends and after each branch, and a
    // visitor walks to the end before turning, so the averaging does not reach across a turn back.
    constexpr double kTurnBackCosine = -0.866;  // a turn of more than 150 degrees
    std::vector<glm::dvec2> even{{simplified[0].x, simplified[0].y}};
    std::vector<size_t> legStart{0};  // index in `even` where each leg starts (its turn-back point)
    for (size_t i = 1; i < simplified.size(); ++i) {
        const glm::dvec2 a(simplified[i - 1].x, simplified[i - 1].y), b(simplified[i].x, simplified[i].y);
        if (i >= 2) {
            const glm::dvec2 before = a - glm::dvec2(simplified[i - 2].x, simplified[i - 2].y), after = b - a;
            if (glm::length(before) > 0.0 && glm::length(after) > 0.0 &&
                glm::dot(glm::normalize(before), glm::normalize(after)) < kTurnBackCosine)
                legStart.push_back(even.size() - 1);
        }
        const int pieces = std::max(1, int(std::ceil(glm::length(b - a) / kResampleMetres)));
        for (int k = 1; k <= pieces; ++k) even.push_back(glm::mix(a, b, double(k) / pieces));
    }
    legStart.push_back(even.size() - 1);
    const int half = std::max(1, int(std::lround(0.5 * kStepMetres / kResampleMetres)));
    std::vector<glm::dvec2> smooth(even.size());
    size_t leg = 0;
    for (size_t i = 0; i < even.size(); ++i) {
        while (leg + 2 < legStart.size() && i > legStart[leg + 1]) ++leg;
        // Symmetric, so a turn-back point stays where it is and the leg's ends are reached.
        const size_t reach = std::min({size_t(half), i - legStart[leg], legStart[leg + 1] - i});
        const size_t from = i - reach, to = i + reach;
        glm::dvec2 sum(0.0);
        for (size_t j = from; j <= to; ++j) sum += even[j];
        smooth[i] = sum / double(to - from + 1);
        if (mesh.locate(smooth[i]) < 0) smooth[i] = even[i];
    }
    return smooth;
}

// The steps before and after each step of the route (their middles a step apart either side of it, 10 cm on the
// middle walk): a crease where the image's heading turns between them by more than the route's by kCreaseDegrees,
// wherever within the middle step the turn lies. Counted once: the count goes on past the step after.
size_t countCreases(const std::vector<glm::dvec2>& route, const std::vector<glm::dvec2>& image) {
    const auto heading = [](glm::dvec2 a, glm::dvec2 b) { return std::atan2(b.y - a.y, b.x - a.x); };
    const auto moves = [](glm::dvec2 a, glm::dvec2 b) { return glm::length(b - a) > 1e-9; };
    const double limit = kCreaseDegrees * M_PI / 180.0;
    size_t creases = 0;
    for (size_t k = 1; k + 2 < route.size();) {
        // Steps (k - 1, k) and (k + 1, k + 2) around the step (k, k + 1).
        if (!moves(route[k - 1], route[k]) || !moves(route[k + 1], route[k + 2]) || !moves(image[k - 1], image[k]) ||
            !moves(image[k + 1], image[k + 2])) {
            ++k;
            continue;
        }
        const double routeTurn = heading(route[k + 1], route[k + 2]) - heading(route[k - 1], route[k]);
        const double imageTurn = heading(image[k + 1], image[k + 2]) - heading(image[k - 1], image[k]);
        if (std::abs(std::remainder(imageTurn - routeTurn, 2.0 * M_PI)) > limit) {
            ++creases;
            k += 3;
        } else {
            ++k;
        }
    }
    return creases;
}

}  // namespace

WalkGain measureWalkGain(const BezierMap& map, const std::vector<glm::dvec2>& route, const EvaluationParameters& thresholds) {
    WalkGain out;
    std::vector<Piece> pieces;
    double pieceVirtual = 0.0, piecePhysical = 0.0;
    const auto close = [&] {
        if (pieceVirtual <= 0.0) return;
        // A metre folded to nothing has an unbounded gain: as the spring metrics do, it counts outside.
        pieces.push_back({pieceVirtual, piecePhysical > 1e-9 ? pieceVirtual / piecePhysical : 1e6});
        pieceVirtual = piecePhysical = 0.0;
    };
    std::vector<glm::dvec2> image(route.size());
    for (size_t i = 0; i < route.size(); ++i) image[i] = map.map(route[i]);
    for (size_t i = 1; i < route.size(); ++i) {
        const double v = glm::length(route[i] - route[i - 1]);
        const double p = glm::length(image[i] - image[i - 1]);
        out.virtualLength += v;
        out.physicalLength += p;
        pieceVirtual += v;
        piecePhysical += p;
        if (pieceVirtual >= 1.0) close();
    }
    close();
    double inside = 0.0;
    for (const Piece& p : pieces) inside += (p.gain >= thresholds.gainLow && p.gain <= thresholds.gainHigh) ? p.length : 0.0;
    out.insideFraction = out.virtualLength > 0.0 ? inside / out.virtualLength : 0.0;
    out.median = weightedQuantile(pieces, 0.5);
    out.p10 = weightedQuantile(pieces, 0.1);
    out.p90 = weightedQuantile(pieces, 0.9);
    if (out.virtualLength > 0.0) out.creasesPer100m = 100.0 * double(countCreases(route, image)) / out.virtualLength;
    return out;
}

std::vector<glm::dvec2> middleWalk(const NavMesh& mesh) {
    if (mesh.faceCount() == 0) return {};
    const skeleton::MeshSkeleton sk = skeleton::meshSkeleton(mesh);
    return walkedAsAVisitorWould(mesh, depthFirstRoute(sk), sk.pixel);
}

std::vector<glm::dvec2> skeletonWalk(const NavMesh& mesh) {
    return mesh.faceCount() == 0 ? std::vector<glm::dvec2>{} : depthFirstRoute(skeleton::meshSkeleton(mesh));
}

}  // namespace foldvr
