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
#include "skeleton.h"

namespace foldvr {
namespace {

using navmesh_grid::WalkableGrid;

// Fine samples per quad side: odd, so that a quad's centre is a fine cell's centre.
constexpr int kFinePerCell = 3;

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
    cv::Mat thin;
    cv::ximgproc::thinning(mask, thin, cv::ximgproc::THINNING_ZHANGSUEN);
    GeneratedPathNetwork out;
    out.floorArea = double(floorCells) * coarse.cell * coarse.cell;
    out.spursPruned = skeleton::pruneSpurs(thin, paths.width / fine.cell);
    for (int y = 1; y + 1 < thin.rows; ++y)
        for (int x = 1; x + 1 < thin.cols; ++x)
            if (thin.at<uchar>(y, x)) {
                // Each pixel's share of the length: half of each step to a neighbour (edge 1, diagonal sqrt 2).
                double share = 0.0;
                for (const cv::Point& d : skeleton::kNeighbours)
                    if (thin.at<uchar>(cv::Point(x, y) + d)) share += 0.5 * (d.x && d.y ? M_SQRT2 : 1.0);
                out.skeletonLength += share * fine.cell;
            }

    // Widened to the width: a quad is on a path when its centre is within half the width of the skeleton, or the
    // skeleton crosses it (so the path stays connected where it runs diagonally through quad corners).
    cv::Mat notSkeleton = thin == 0;
    cv::Mat distance;
    cv::distanceTransform(notSkeleton, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    std::vector<char> onPath(quadFits.size(), 0);
    for (int r = 0; r < coarse.rows; ++r)
        for (int c = 0; c < coarse.columns; ++c) {
            if (!floor[coarse.index(c, r)]) continue;
            const cv::Rect block(pad + c * kFinePerCell, pad + r * kFinePerCell, kFinePerCell, kFinePerCell);
            const float centre = distance.at<float>(block.y + kFinePerCell / 2, block.x + kFinePerCell / 2);
            onPath[coarse.index(c, r)] = double(centre) * fine.cell <= 0.5 * paths.width + 1e-6 || cv::countNonZero(thin(block)) > 0;
        }
    out.navmesh.floorHeight = fine.floorHeight;
    out.navmesh.walkableCells = size_t(std::count(onPath.begin(), onPath.end(), 1));
    const std::vector<char> kept = navmesh_grid::largestEdgeConnectedPiece(onPath, coarse.columns, coarse.rows, out.navmesh.keptCells);
    out.navmesh.mesh = navmesh_grid::quadsOfCells(kept, coarse);
    return out;
}

}  // namespace foldvr
