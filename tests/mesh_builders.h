#pragma once
// Navigation meshes built in code for the tests, grouped by shape (grid rooms, corridors, L shapes).
#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "foldvr/core/navmesh/navmesh.h"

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

// Axis-aligned boxes (x0, z0)-(x1, z1) of any size, vertices shared by position.
struct MeshBuilder {
    RawPolygonMesh raw;
    std::map<std::pair<double, double>, int> index;
    int vertex(double x, double z) {
        const auto [it, added] = index.try_emplace({x, z}, int(raw.vertices.size()));
        if (added) raw.vertices.push_back({x, 0.0, z});
        return it->second;
    }
    // Counter-clockwise seen from +Y: (x0,z0), (x0,z1), (x1,z1), (x1,z0).
    void box(double x0, double z0, double x1, double z1) {
        raw.faces.push_back({vertex(x0, z0), vertex(x0, z1), vertex(x1, z1), vertex(x1, z0)});
    }
    NavMesh build(const std::string& name) const { return NavMesh::fromRaw(raw, name); }
};

// Arms along +x and +z from the unit cell at the origin; the inner corner is (1, 1).
// Faces: 0, 1, 2 along x; 3, 4 along z.
inline NavMesh lShape() {
    MeshBuilder b;
    for (int i = 0; i < 3; ++i) b.box(i, 0, i + 1, 1);
    for (int j = 1; j < 3; ++j) b.box(0, j, 1, j + 1);
    return b.build("L");
}

// Two 1 m corridors along z, 0.3 m apart (a thin wall at x in [1, 1.3]), joined by a row at z in [10, 11].
inline NavMesh thinWallCorridors() {
    MeshBuilder b;
    for (int j = 0; j < 10; ++j) {
        b.box(0, j, 1, j + 1);
        b.box(1.3, j, 2.3, j + 1);
    }
    b.box(0, 10, 1, 11);
    b.box(1, 10, 1.3, 11);
    b.box(1.3, 10, 2.3, 11);
    return b.build("corridors");
}

// A 1 m wide strip of 0.5 m quads along x in [0, length] (two rows).
inline NavMesh halfMetreStrip(double length) {
    MeshBuilder b;
    for (int i = 0; i < int(length / 0.5); ++i)
        for (int j = 0; j < 2; ++j) b.box(0.5 * i, 0.5 * j, 0.5 * (i + 1), 0.5 * (j + 1));
    return b.build("strip");
}

}  // namespace foldvr::test
