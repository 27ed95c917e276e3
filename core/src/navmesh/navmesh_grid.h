#pragma once
// The walkable-floor grid behind navmesh_autogen.h, shared by the whole-floor and the path-network generators.
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"

namespace foldvr {

class Context;
struct Scene;

namespace navmesh_grid {

// Square cells of `cell` metres from `origin` (the scene's lowest x, z), row-major (rows along z).
struct WalkableGrid {
    int columns = 0, rows = 0;
    glm::dvec2 origin{0.0};
    double cell = 1.0;
    double floorHeight = 0.0;
    std::vector<char> walkable;  // per cell: 1 where all its samples stand at the floor height with head room
    size_t walkableCells = 0;
    size_t index(int column, int row) const { return size_t(row) * size_t(columns) + size_t(column); }
};

// Throws InputError(sourceName, ...) for parameters out of range, a scene without floor, or no walkable cell.
WalkableGrid sampleWalkableGrid(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                const std::string& sourceName, Context& context);

// The largest piece of `cells` connected through shared cell edges (ties: the one met first in row-major order).
std::vector<char> largestEdgeConnectedPiece(const std::vector<char>& cells, int columns, int rows, size_t& keptCells);

// Where a face of `mesh` must stand on walkable floor for a visitor to use it: its centre first, then its corners
// pulled a quarter toward the centre (a corner may reach a few centimetres past the floor's sampled edge).
std::vector<glm::dvec2> floorProbePoints(const RawPolygonMesh& mesh, size_t face);

// One quad per set cell of a grid shaped like `grid`, vertices shared at the grid nodes.
RawPolygonMesh quadsOfCells(const std::vector<char>& cells, const WalkableGrid& grid);

}  // namespace navmesh_grid
}  // namespace foldvr
