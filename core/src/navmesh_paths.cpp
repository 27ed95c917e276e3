// Path networks from the walkable floor (navmesh_autogen.h, docs/method.md "Path networks").
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "foldvr/errors.h"
#include "foldvr/navmesh_autogen.h"
#include "navmesh_grid.h"

namespace foldvr {
namespace {

using navmesh_grid::WalkableGrid;

// Fine samples per quad side: odd, so that a quad's centre is a fine cell's centre.
constexpr int kFinePerCell = 3;

const cv::Point kNeighbours[8] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
// The same neighbours in circular order.
const cv::Point kAround[8] = {{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};

// Branches leaving a skeleton pixel: the 0 -> 1 transitions around it (the crossing number). Counting neighbours
// instead would take the corner pixel of a thinned staircase, which has three neighbours, for a junction.
int branchesAt(const cv::Mat& skeleton, cv::Point p) {
    int n = 0;
    for (int i = 0; i < 8; ++i) n += !skeleton.at<uchar>(p + kAround[i]) && skeleton.at<uchar>(p + kAround[(i + 1) % 8]);
    return n;
}

// Removes the branches that run from an end point to a junction in less than `minLength` pixels, until none is
// left (a removed spur can leave a shorter one behind at the same junction). A branch from end to end is the
// whole skeleton of a corridor and is kept. The image has a zero border, so neighbours never leave it.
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

}  // namespace

GeneratedPathNetwork generatePathNetwork(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                         const PathNetworkParameters& paths, const std::string& sourceName,
                                         Context& context) {
    if (!(paths.width >= 0.3 && paths.width <= 10.0)) {
        std::ostringstream m;
        m << "path width " << paths.width << " is outside [0.3, 10]";
        throw InputError(sourceName, m.str());
    }
    if (!(parameters.cellSize <= 0.5 * paths.width + 1e-9)) {
        std::ostringstream m;
        m << "quads of " << parameters.cellSize << " m are wider than half the " << paths.width
          << " m path width: a path must be at least two quads across to stay connected through its turns";
        throw InputError(sourceName, m.str());
    }
    NavMeshGenerationParameters fineParameters = parameters;
    fineParameters.cellSize = parameters.cellSize / kFinePerCell;
    const WalkableGrid fine = navmesh_grid::sampleWalkableGrid(scene, fineParameters, sourceName, context);

    // The quad grid: a quad can stand where all its fine cells are walkable, and those quads' largest piece is
    // the floor the skeleton is taken from (so the skeleton only runs where quads can follow it).
    WalkableGrid coarse;
    coarse.cell = parameters.cellSize;
    coarse.origin = fine.origin;
    coarse.floorHeight = fine.floorHeight;
    coarse.columns = (fine.columns + kFinePerCell - 1) / kFinePerCell;
    coarse.rows = (fine.rows + kFinePerCell - 1) / kFinePerCell;
    std::vector<char> quadFits(size_t(coarse.columns) * size_t(coarse.rows), 0);
    for (int r = 0; r < coarse.rows; ++r)
        for (int c = 0; c < coarse.columns; ++c) {
            bool all = true;
            for (int fr = r * kFinePerCell; all && fr < (r + 1) * kFinePerCell; ++fr)
                for (int fc = c * kFinePerCell; all && fc < (c + 1) * kFinePerCell; ++fc)
                    all = fr < fine.rows && fc < fine.columns && fine.walkable[fine.index(fc, fr)];
            quadFits[coarse.index(c, r)] = all;
        }
    size_t floorCells = 0;
    const std::vector<char> floor = navmesh_grid::largestEdgeConnectedPiece(quadFits, coarse.columns, coarse.rows, floorCells);
    if (floorCells == 0) throw InputError(sourceName, "no quad of " + std::to_string(parameters.cellSize) + " m fits on the walkable floor");

    // The floor at fine resolution with a one-pixel zero border, thinned to its skeleton (Zhang-Suen keeps the
    // topology: branches and loops around obstacles stay).
    const int pad = 1;
    cv::Mat mask = cv::Mat::zeros(coarse.rows * kFinePerCell + 2 * pad, coarse.columns * kFinePerCell + 2 * pad, CV_8U);
    for (int r = 0; r < coarse.rows; ++r)
        for (int c = 0; c < coarse.columns; ++c)
            if (floor[coarse.index(c, r)])
                mask(cv::Rect(pad + c * kFinePerCell, pad + r * kFinePerCell, kFinePerCell, kFinePerCell)).setTo(255);
    cv::Mat skeleton;
    cv::ximgproc::thinning(mask, skeleton, cv::ximgproc::THINNING_ZHANGSUEN);
    GeneratedPathNetwork out;
    out.floorArea = double(floorCells) * coarse.cell * coarse.cell;
    out.spursPruned = pruneSpurs(skeleton, paths.width / fine.cell);
    for (int y = 1; y + 1 < skeleton.rows; ++y)
        for (int x = 1; x + 1 < skeleton.cols; ++x)
            if (skeleton.at<uchar>(y, x)) {
                // Each pixel's share of the length: half of each step to a neighbour (edge 1, diagonal sqrt 2).
                double share = 0.0;
                for (const cv::Point& d : kNeighbours)
                    if (skeleton.at<uchar>(cv::Point(x, y) + d)) share += 0.5 * (d.x && d.y ? M_SQRT2 : 1.0);
                out.skeletonLength += share * fine.cell;
            }

    // Widened to the width: a quad is on a path when its centre is within half the width of the skeleton, or the
    // skeleton crosses it (so the path stays connected where it runs diagonally through quad corners).
    cv::Mat notSkeleton = skeleton == 0;
    cv::Mat distance;
    cv::distanceTransform(notSkeleton, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    std::vector<char> onPath(quadFits.size(), 0);
    for (int r = 0; r < coarse.rows; ++r)
        for (int c = 0; c < coarse.columns; ++c) {
            if (!floor[coarse.index(c, r)]) continue;
            const cv::Rect block(pad + c * kFinePerCell, pad + r * kFinePerCell, kFinePerCell, kFinePerCell);
            const float centre = distance.at<float>(block.y + kFinePerCell / 2, block.x + kFinePerCell / 2);
            onPath[coarse.index(c, r)] = double(centre) * fine.cell <= 0.5 * paths.width + 1e-6 || cv::countNonZero(skeleton(block)) > 0;
        }
    out.navmesh.floorHeight = fine.floorHeight;
    out.navmesh.walkableCells = size_t(std::count(onPath.begin(), onPath.end(), 1));
    const std::vector<char> kept = navmesh_grid::largestEdgeConnectedPiece(onPath, coarse.columns, coarse.rows, out.navmesh.keptCells);
    out.navmesh.mesh = navmesh_grid::quadsOfCells(kept, coarse);
    return out;
}

}  // namespace foldvr
