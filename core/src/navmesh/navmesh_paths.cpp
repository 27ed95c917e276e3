// Path networks from the walkable floor (navmesh_autogen.h, docs/method.md "Path networks").
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/runtime/errors.h"
#include "navmesh_aligned_paths.h"
#include "navmesh_grid.h"
#include "skeleton.h"
#include "skeleton_graph.h"

namespace foldvr {
namespace {

using navmesh_grid::WalkableGrid;

// Quads per quarter turn in the tightest turn the room leaves a path: each spring pair then turns by at most 22.5
// degrees there, a quarter of the crumple angle, so the folding bends a path over several quads instead of
// kinking it at one (docs/method.md "Path networks", quad size).
constexpr double kQuadsPerQuarterTurn = 4.0;
// Fine samples per quad side: odd, so that a quad's centre is a fine cell's centre.
constexpr int kFinePerCell = 3;

// The quads of the mesh that leave the walkable floor (their centres): a probe point of theirs
// (navmesh_grid::floorProbePoints) is not on a walkable fine cell.
std::vector<glm::dvec2> quadsOffTheFloor(const RawPolygonMesh& mesh, const WalkableGrid& fine) {
    const auto walkable = [&](glm::dvec2 p) {
        const int c = int(std::floor((p.x - fine.origin.x) / fine.cell)), r = int(std::floor((p.y - fine.origin.y) / fine.cell));
        return c >= 0 && r >= 0 && c < fine.columns && r < fine.rows && fine.walkable[fine.index(c, r)];
    };
    std::vector<glm::dvec2> off;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<glm::dvec2> probe = navmesh_grid::floorProbePoints(mesh, f);
        if (!std::all_of(probe.begin(), probe.end(), walkable)) off.push_back(probe.front());
    }
    return off;
}

// The centres of the quads two of which overlap in the top view, when overlaps are all that is wrong with the mesh
// (none otherwise).
std::vector<glm::dvec2> overlappingQuads(const RawPolygonMesh& mesh, const NavMeshReport& report) {
    std::vector<glm::dvec2> out;
    const auto centre = [&](int f) {
        glm::dvec2 c(0.0);
        for (const int v : mesh.faces[size_t(f)]) c += glm::dvec2(mesh.vertices[size_t(v)].x, mesh.vertices[size_t(v)].z);
        return c / double(mesh.faces[size_t(f)].size());
    };
    for (const NavMeshIssue& issue : report.issues) {
        if (issue.problem != NavMeshProblem::Overlap || issue.face < 0 || issue.otherFace < 0) return {};
        out.push_back(centre(issue.face));
        out.push_back(centre(issue.otherFace));
    }
    return out;
}

// Whether the graph's nodes that edges reach stay connected without edge `removed`.
bool connectedWithout(const SkeletonGraph& graph, size_t removed) {
    std::vector<std::vector<int>> next(graph.nodes.size());
    for (size_t e = 0; e < graph.edges.size(); ++e)
        if (e != removed) next[size_t(graph.edges[e].from)].push_back(graph.edges[e].to), next[size_t(graph.edges[e].to)].push_back(graph.edges[e].from);
    std::vector<char> seen(graph.nodes.size(), 0);
    std::vector<int> stack{graph.edges[removed].from};
    seen[size_t(stack.back())] = 1;
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        for (const int m : next[size_t(n)])
            if (!seen[size_t(m)]) seen[size_t(m)] = 1, stack.push_back(m);
    }
    for (size_t e = 0; e < graph.edges.size(); ++e)
        if (e != removed && (!seen[size_t(graph.edges[e].from)] || !seen[size_t(graph.edges[e].to)])) return false;
    return seen[size_t(graph.edges[removed].to)];
}

// A node that two edges meet at and no other (left when a third edge went) is no junction: the two edges become one,
// so the strip runs on through it instead of a fan.
void joinThrough(SkeletonGraph& graph, int node) {
    if (graph.nodes[size_t(node)].degree != 2) return;
    std::vector<size_t> at;
    for (size_t e = 0; e < graph.edges.size(); ++e)
        if (graph.edges[e].from == node || graph.edges[e].to == node) at.push_back(e);
    if (at.size() != 2) return;  // a loop closed on the node: it stays one
    SkeletonGraph::Edge a = graph.edges[at[0]], b = graph.edges[at[1]];
    // a runs into the node, b out of it.
    const auto reversed = [](SkeletonGraph::Edge& e) {
        std::reverse(e.points.begin(), e.points.end());
        std::reverse(e.halfWidth.begin(), e.halfWidth.end());
        std::reverse(e.squeeze.begin(), e.squeeze.end());
        std::swap(e.from, e.to);
    };
    if (a.from == node) reversed(a);
    if (b.to == node) reversed(b);
    if (!a.squeeze.empty() || !b.squeeze.empty()) {  // an empty squeeze is all 1
        a.squeeze.resize(a.points.size(), 1.0);
        b.squeeze.resize(b.points.size(), 1.0);
        a.squeeze.insert(a.squeeze.end(), b.squeeze.begin() + 1, b.squeeze.end());
    }
    a.points.insert(a.points.end(), b.points.begin() + 1, b.points.end());
    a.halfWidth.insert(a.halfWidth.end(), b.halfWidth.begin() + 1, b.halfWidth.end());
    a.to = b.to;
    graph.edges.erase(graph.edges.begin() + long(at[1]));
    graph.edges[at[0]] = std::move(a);
    graph.nodes[size_t(node)].degree = 0;
}

// Where the strips cannot be built, two paths run too close for them: their strips overlap (two paths closer
// together than the width over open floor, such as a branch of the skeleton dipping beside another around a small
// obstacle), or a fan quad cannot be convex (two paths leaving a junction almost side by side). To the visitor such
// paths are one walkable area, so one of them goes: the shortest edge within half a width of the quads concerned that
// is a spur or lies on a loop (so every other path stays reachable) is removed, and a node left between two edges
// joins them. False when there is none.
bool removeCrowdedEdge(SkeletonGraph& graph, const std::vector<glm::dvec2>& overlapping, double width) {
    size_t best = graph.edges.size();
    double shortest = std::numeric_limits<double>::infinity();
    for (size_t e = 0; e < graph.edges.size(); ++e) {
        const auto& edge = graph.edges[e];
        const bool near = std::any_of(edge.points.begin(), edge.points.end(), [&](glm::dvec2 p) {
            return std::any_of(overlapping.begin(), overlapping.end(), [&](glm::dvec2 c) { return glm::length(p - c) < 0.5 * width; });
        });
        const double length = edge.step * double(edge.points.size() - 1);
        const bool spur = graph.nodes[size_t(edge.from)].degree == 1 || graph.nodes[size_t(edge.to)].degree == 1;
        if (near && edge.from != edge.to && length < shortest && (spur || connectedWithout(graph, e))) best = e, shortest = length;
    }
    if (best == graph.edges.size() || graph.edges.size() < 2) return false;
    const std::array<int, 2> ends{graph.edges[best].from, graph.edges[best].to};
    graph.edges.erase(graph.edges.begin() + long(best));
    for (const int node : ends) {
        --graph.nodes[size_t(node)].degree;
        joinThrough(graph, node);
    }
    return true;
}

// A path squeezed where the floor is narrower than a quarter of the width each side keeps at least half of that.
constexpr double kLeastSqueeze = 0.5;

// Quads following the paths of `graph` on the floor of `fine`: where quads would leave the floor, the paths within
// a width of them are narrowed by a third and the mesh built again; where two paths' strips overlap, one of them goes
// (removeCrowdedEdge); a few times. False with `problem` set when no such mesh is found.
bool quadsAlongThePaths(SkeletonGraph graph, const WalkableGrid& fine, double width, double quadLength,
                        RawPolygonMesh& mesh, std::string& problem) {
    constexpr int kNarrowings = 4;
    // What went wrong first is what the designer is told when no mesh is found: the removals only follow from it.
    std::string first;
    const auto failed = [&] {
        if (!first.empty()) problem = first;
        return false;
    };
    for (int attempt = 0, narrowings = 0; narrowings <= kNarrowings && attempt <= 2 * kNarrowings; ++attempt) {
        glm::dvec2 where(0.0);
        if (!alignedPathQuads(graph, width, quadLength, fine.floorHeight, mesh, problem, {}, &where)) {
            if (first.empty()) first = problem;
            if (!removeCrowdedEdge(graph, {where}, width)) return failed();
            continue;
        }
        const NavMeshReport report = validateNavMesh(mesh);
        if (!report.ok()) {
            problem = report.summary();
            if (first.empty()) first = problem;
            if (!removeCrowdedEdge(graph, overlappingQuads(mesh, report), width)) return failed();
            continue;
        }
        const std::vector<glm::dvec2> off = quadsOffTheFloor(mesh, fine);
        if (off.empty()) return true;
        problem = std::to_string(off.size()) + " quads following the paths would leave the walkable floor";
        if (first.empty()) first = problem;
        ++narrowings;
        // The floor half-width narrows a strip down to its least half-width (stripHalfWidth); past that the path is
        // squeezed instead, to at most half of it: where the floor is that narrow, so is the path.
        const auto narrowed = [&](double& halfWidth, double& squeeze) {
            if (floorNarrowsTheStrip(halfWidth, width, quadLength)) halfWidth *= 2.0 / 3.0;
            else squeeze = std::max(kLeastSqueeze, squeeze * 2.0 / 3.0);
        };
        for (const glm::dvec2& c : off) {
            for (auto& e : graph.edges) {
                if (e.squeeze.empty()) e.squeeze.assign(e.points.size(), 1.0);
                for (size_t k = 0; k < e.points.size(); ++k)
                    if (glm::length(e.points[k] - c) < width) narrowed(e.halfWidth[k], e.squeeze[k]);
            }
            for (auto& n : graph.nodes)
                if (glm::length(n.position - c) < width) narrowed(n.halfWidth, n.squeeze);
        }
    }
    return failed();
}

// The network with quads of parameters.cellSize, before any split for the room.
GeneratedPathNetwork quadsOfPaths(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                  const PathNetworkParameters& paths, const std::string& sourceName, Context& context) {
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

    if (paths.followPaths) {
        // The half-widths from the walkable floor itself, not from the quad-sized cells (a staircase where the
        // floor runs diagonally).
        skeleton::MeshSkeleton raster;
        raster.mask = cv::Mat::zeros(mask.size(), CV_8U);
        for (int r = 0; r < fine.rows && r + 2 * pad < mask.rows; ++r)
            for (int c = 0; c < fine.columns && c + 2 * pad < mask.cols; ++c)
                if (fine.walkable[fine.index(c, r)]) raster.mask.at<uchar>(r + pad, c + pad) = 255;
        raster.thin = thin;
        raster.pixel = fine.cell;
        raster.origin = fine.origin + (0.5 - pad) * fine.cell;  // pixel (1, 1) is fine cell (0, 0), centred
        const SkeletonGraph graph = skeletonGraph(raster, fine.cell);
        RawPolygonMesh aligned;
        std::string problem = "the floor has no skeleton";
        if (!graph.edges.empty() && quadsAlongThePaths(graph, fine, paths.width, parameters.cellSize, aligned, problem)) {
            out.navmesh.floorHeight = fine.floorHeight;
            out.navmesh.walkableCells = out.navmesh.keptCells = aligned.faces.size();
            out.navmesh.mesh = std::move(aligned);
            out.followsPaths = true;
            return out;
        }
        out.gridReason = problem;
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

}  // namespace

double pathQuadLengthLimit(double width, double roomShorterSide) {
    if (!(roomShorterSide > 0.0)) return std::numeric_limits<double>::infinity();
    // The centre line's radius in the tightest turn the room leaves a path, but no less than half the width (a
    // tighter turn folds the strip's inner edge): a quarter turn at it spans four quads.
    const double radius = std::max(0.5 * (roomShorterSide - width), 0.5 * width);
    return 0.5 * M_PI * radius / kQuadsPerQuarterTurn;
}

int pathSplitsForRoom(double quadLength, double width, double roomShorterSide) {
    const double limit = pathQuadLengthLimit(width, roomShorterSide);
    int splits = 0;
    for (double length = quadLength; length > limit + 1e-9; length *= 0.5) ++splits;
    return splits;
}

GeneratedPathNetwork generatePathNetwork(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                         const PathNetworkParameters& paths, const std::string& sourceName,
                                         Context& context) {
    if (!(paths.roomShorterSide >= 0.0 && std::isfinite(paths.roomShorterSide)))
        throw InputError(sourceName, "the room's shorter side must be a non-negative number of metres");
    GeneratedPathNetwork out = quadsOfPaths(scene, parameters, paths, sourceName, context);
    out.quadLength = parameters.cellSize;
    out.splits = pathSplitsForRoom(parameters.cellSize, paths.width, paths.roomShorterSide);
    for (int k = 0; k < out.splits; ++k) {
        out.navmesh.mesh = quadsSplitInFour(out.navmesh.mesh);
        out.quadLength *= 0.5;
        out.navmesh.walkableCells *= 4;  // counted in quads, as keptCells
        out.navmesh.keptCells = out.navmesh.mesh.faces.size();
    }
    out.roomShorterSide = paths.roomShorterSide;
    return out;
}

std::string describePathQuads(const GeneratedPathNetwork& network) {
    std::string text;
    if (network.followsPaths) {
        text = "the quads follow the paths (" + std::to_string(2 << network.splits) + " across, a fan of quads at each junction)";
    } else {
        text = "grid quads (a staircase where a path runs diagonally)";
        if (!network.gridReason.empty()) text += ": quads following the paths could not be built (" + network.gridReason + ")";
    }
    if (network.splits > 0) {
        std::ostringstream m;
        m.precision(3);
        m << "; every quad split in four" << (network.splits > 1 ? " " + std::to_string(network.splits) + " times" : "")
          << ", to quads about " << network.quadLength << " m long, so that the tightest turn a " << network.roomShorterSide
          << " m room leaves the paths spans four quads per quarter turn";
        text += m.str();
    }
    return text;
}

}  // namespace foldvr
