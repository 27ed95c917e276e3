// Point location on the navigation mesh: a uniform grid over face boxes finds the candidates, CGAL's exact
// orientation predicate decides containment.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/common.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "navmesh_topology.h"

namespace foldvr {
namespace navmesh_detail {
namespace {

struct Box2 {
    glm::dvec2 lo, hi;
};

// The cell of coordinate x along one axis. Subtraction, division and floor are monotone in IEEE arithmetic, so a
// point inside a face's closed box always falls in one of the cells the box was entered in.
int cellOf(double x, double origin, double cellSize, int count) {
    const double cell = std::floor((x - origin) / cellSize);
    if (!(cell > 0.0)) return 0;  // also NaN, from extents that overflow
    return cell >= double(count - 1) ? count - 1 : static_cast<int>(cell);
}

// Enters every face in the cells its box covers; false (and nothing kept) when that would exceed `maxEntries`.
bool fillGrid(FaceGrid& grid, const std::vector<Box2>& boxes, std::int64_t maxEntries) {
    const size_t cellCount = size_t(grid.columns) * size_t(grid.rows);
    std::vector<std::int64_t> counts(cellCount + 1, 0);
    std::int64_t total = 0;
    const auto forEachCell = [&](const Box2& box, auto&& visit) {
        const int c0 = cellOf(box.lo.x, grid.origin.x, grid.cellSize, grid.columns);
        const int c1 = cellOf(box.hi.x, grid.origin.x, grid.cellSize, grid.columns);
        const int r0 = cellOf(box.lo.y, grid.origin.y, grid.cellSize, grid.rows);
        const int r1 = cellOf(box.hi.y, grid.origin.y, grid.cellSize, grid.rows);
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) visit(size_t(r) * size_t(grid.columns) + size_t(c));
    };
    for (const Box2& box : boxes) {
        const std::int64_t cells = std::int64_t(cellOf(box.hi.x, grid.origin.x, grid.cellSize, grid.columns) -
                                                cellOf(box.lo.x, grid.origin.x, grid.cellSize, grid.columns) + 1) *
                                   (cellOf(box.hi.y, grid.origin.y, grid.cellSize, grid.rows) -
                                    cellOf(box.lo.y, grid.origin.y, grid.cellSize, grid.rows) + 1);
        total += cells;
        if (total > maxEntries) return false;
    }
    for (const Box2& box : boxes) forEachCell(box, [&](size_t cell) { ++counts[cell + 1]; });
    grid.cellStart.assign(cellCount + 1, 0);
    for (size_t c = 0; c < cellCount; ++c) grid.cellStart[c + 1] = grid.cellStart[c] + int(counts[c + 1]);
    grid.cellFaces.assign(size_t(total), -1);
    std::vector<int> next(grid.cellStart.begin(), grid.cellStart.end() - 1);
    // Faces are entered in ascending order, so each cell's list is ascending and locate can stop at the first hit.
    for (size_t f = 0; f < boxes.size(); ++f) forEachCell(boxes[f], [&](size_t cell) { grid.cellFaces[size_t(next[cell]++)] = int(f); });
    return true;
}

}  // namespace

void buildFaceGrid(NavMeshTopology& topology) {
    const auto& mesh = topology.mesh;
    std::vector<Box2> boxes(topology.faces.size());
    double sizeSum = 0.0;
    for (size_t f = 0; f < boxes.size(); ++f) {
        Box2 box{glm::dvec2(INFINITY), glm::dvec2(-INFINITY)};
        for (int v : topology.faces[f]) {
            const auto& p = mesh.point(NavMeshTopology::Mesh::VertexHandle(v));
            box.lo = glm::min(box.lo, glm::dvec2(p[0], p[2]));
            box.hi = glm::max(box.hi, glm::dvec2(p[0], p[2]));
        }
        sizeSum += std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
        boxes[f] = box;
    }
    FaceGrid& grid = topology.grid;
    grid.origin = topology.lo;
    const glm::dvec2 extent = topology.hi - topology.lo;
    // Cells about the size of a face give one or two candidates per look-up on grid-like meshes.
    const double faces = double(std::max<size_t>(boxes.size(), 1));
    double cellSize = sizeSum / faces;
    if (!(cellSize > 0.0) || !std::isfinite(cellSize)) cellSize = std::max({extent.x, extent.y, 1.0});
    // At most a few cells per face, and a few entries per face; a coarser grid when a mesh of long slivers needs more.
    const double maxCells = 4.0 * faces + 16.0;
    const std::int64_t maxEntries = 16 * std::int64_t(faces) + 1024;
    if (!std::isfinite(extent.x) || !std::isfinite(extent.y)) {  // coordinates near the double range: one cell
        grid.cellSize = 1.0;
        grid.columns = grid.rows = 1;
        fillGrid(grid, boxes, INT32_MAX);
        return;
    }
    for (;;) {
        const double columns = std::floor(extent.x / cellSize) + 1.0, rows = std::floor(extent.y / cellSize) + 1.0;
        if (columns * rows > maxCells) {
            cellSize *= std::max(std::sqrt(columns * rows / maxCells), 1.01);
            continue;
        }
        grid.cellSize = cellSize;
        grid.columns = int(columns);
        grid.rows = int(rows);
        if (fillGrid(grid, boxes, maxEntries)) return;
        cellSize *= 2.0;
    }
}

}  // namespace navmesh_detail

int NavMesh::locate(glm::dvec2 p) const {
    const NavMeshTopology& t = *topology_;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return -1;
    if (p.x < t.lo.x || p.y < t.lo.y || p.x > t.hi.x || p.y > t.hi.y) return -1;
    const navmesh_detail::FaceGrid& grid = t.grid;
    const int column = navmesh_detail::cellOf(p.x, grid.origin.x, grid.cellSize, grid.columns);
    const int row = navmesh_detail::cellOf(p.y, grid.origin.y, grid.cellSize, grid.rows);
    const size_t cell = size_t(row) * size_t(grid.columns) + size_t(column);
    const navmesh_detail::Point2 q = navmesh_detail::topViewPoint(p);
    for (int i = grid.cellStart[cell]; i < grid.cellStart[cell + 1]; ++i) {
        const int f = grid.cellFaces[size_t(i)];
        std::array<navmesh_detail::Point2, 4> quad;
        for (int k = 0; k < 4; ++k) quad[k] = navmesh_detail::topViewPoint(vertex(t.faces[size_t(f)][k]));
        if (navmesh_detail::closedConvexQuadContains(quad, q)) return f;  // the lowest index, as lists are ascending
    }
    return -1;
}

}  // namespace foldvr
