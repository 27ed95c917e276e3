#pragma once
// The heavy half of navmesh.h: OpenMesh topology, the point locator and the exact top-view predicates shared by
// validation and location. Only the .cpp files that need OpenMesh or CGAL include this header.
#include <array>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "foldvr/core/navmesh/navmesh.h"

namespace foldvr {

namespace navmesh_detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;

// Seen from +Y with a right-handed frame, x points right and -z points up. Mapping (x, z) to CGAL's (x, -z) makes
// "counter-clockwise seen from +Y" exactly CGAL::COUNTERCLOCKWISE; negation is exact, so no predicate changes sign.
inline Point2 topViewPoint(double x, double z) { return Point2(x, -z); }
inline Point2 topViewPoint(glm::dvec2 p) { return topViewPoint(p.x, p.y); }

// True when p lies in the closed convex polygon `quad` (counter-clockwise in CGAL's frame), decided exactly.
inline bool closedConvexQuadContains(const std::array<Point2, 4>& quad, const Point2& p) {
    for (int i = 0; i < 4; ++i)
        if (CGAL::orientation(quad[i], quad[(i + 1) % 4], p) == CGAL::RIGHT_TURN) return false;
    return true;
}

// Twice the signed area of a top-view polygon, positive when counter-clockwise seen from +Y. Coordinates are taken
// relative to the first vertex so that floors far from the origin keep their precision.
inline double twiceSignedArea(const std::vector<glm::dvec2>& polygon) {
    double sum = 0.0;
    const glm::dvec2 origin = polygon.empty() ? glm::dvec2(0.0) : polygon[0];
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i] - origin, b = polygon[(i + 1) % polygon.size()] - origin;
        sum += a.y * b.x - a.x * b.y;  // (z_i x_{i+1} - x_i z_{i+1}): the +Y component of the face normal
    }
    return sum;
}

// A uniform grid over the faces' bounding boxes. The navigation meshes are grids of nearly equal cells, so a
// uniform grid gives O(1) look-ups with plain vectors, which also keeps NavMesh cheap to copy (CGAL's AABB tree
// holds pointers into its primitives and has no exact point-in-box query for 2D boxes).
struct FaceGrid {
    glm::dvec2 origin{0.0};
    double cellSize = 1.0;
    int columns = 0, rows = 0;
    std::vector<int> cellStart;  // CSR: faces of cell c are cellFaces[cellStart[c] .. cellStart[c + 1])
    std::vector<int> cellFaces;  // ascending face index within each cell
};

}  // namespace navmesh_detail

// OpenMesh's default points are floats; metres far from the origin need doubles to survive a load/save round trip.
struct NavMeshTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
};

struct NavMeshTopology {
    using Mesh = OpenMesh::PolyMesh_ArrayKernelT<NavMeshTraits>;
    Mesh mesh;                            // vertex and face handles in file order; points are (x, floorY, z)
    double floorY = 0.0;
    std::vector<std::array<int, 4>> faces;  // file order of each face's vertices (OpenMesh may start elsewhere)
    std::vector<double> faceAreas;
    glm::dvec2 lo{0.0}, hi{0.0};          // top-view bounds of the vertices used by faces
    navmesh_detail::FaceGrid grid;
};

namespace navmesh_detail {
// Fills topology.grid from topology.faces and the mesh points (navmesh_locate.cpp).
void buildFaceGrid(NavMeshTopology& topology);
}  // namespace navmesh_detail

}  // namespace foldvr
