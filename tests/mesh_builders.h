#pragma once
// Navigation meshes built in code for the tests, grouped by shape (grid rooms, corridors, L shapes).
#include <algorithm>
#include <utility>
#include <vector>

#include "foldvr/navmesh.h"

namespace foldvr::test {

// A navigation mesh of grid cells (column, row) of `size` metres: x = column, z = row, at height 0; vertices shared.
// (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0) is counter-clockwise seen from +Y.
inline NavMesh cellMesh(const std::vector<std::pair<int, int>>& cells, double size = 1.0) {
    RawPolygonMesh raw;
    std::vector<std::pair<int, int>> nodes;
    const auto node = [&](int c, int r) {
        const auto it = std::find(nodes.begin(), nodes.end(), std::pair{c, r});
        if (it != nodes.end()) return int(it - nodes.begin());
        nodes.push_back({c, r});
        raw.vertices.push_back({c * size, 0.0, r * size});
        return int(nodes.size() - 1);
    };
    for (const auto& [c, r] : cells) raw.faces.push_back({node(c, r), node(c, r + 1), node(c + 1, r + 1), node(c + 1, r)});
    return NavMesh::fromRaw(raw, "test mesh");
}

// A wide room of columns x rows cells.
inline NavMesh grid(int columns, int rows, double size = 1.0) {
    std::vector<std::pair<int, int>> cells;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) cells.push_back({c, r});
    return cellMesh(cells, size);
}

// A corridor one cell wide: 7 cells along x, then 5 along z from the last one (12 quads, a 12 m centreline).
inline NavMesh lCorridor() {
    std::vector<std::pair<int, int>> cells;
    for (int c = 0; c < 7; ++c) cells.push_back({c, 0});
    for (int r = 1; r <= 5; ++r) cells.push_back({6, r});
    return cellMesh(cells);
}

}  // namespace foldvr::test
