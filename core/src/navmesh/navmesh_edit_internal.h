#pragma once
// Helpers shared by the navigation-mesh edit commands (navmesh_edit.cpp, navmesh_edit_path.cpp). Internal to core.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/core/navmesh/navmesh.h"

namespace foldvr::edit_detail {

// New corners closer than this to an existing vertex reuse it: snapping puts them exactly on it, and 1e-6 m is far
// below any meaningful cell size.
inline constexpr double kReuseDistance = 1e-6;

inline glm::dvec2 top(const glm::dvec3& p) { return {p.x, p.z}; }

// An existing vertex at p, or a new one at the floor height.
inline int findOrAddVertex(RawPolygonMesh& mesh, glm::dvec2 p, double floorHeight) {
    for (size_t v = 0; v < mesh.vertices.size(); ++v)
        if (glm::length(top(mesh.vertices[v]) - p) <= kReuseDistance) return int(v);
    mesh.vertices.emplace_back(p.x, floorHeight, p.y);
    return int(mesh.vertices.size() - 1);
}

}  // namespace foldvr::edit_detail
