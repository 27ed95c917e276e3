#pragma once
// The navigation mesh M as plain arrays: what the runtime needs of it (the Bezier map, tracking, the faces drawn
// around the user), without OpenMesh or CGAL. The editor's NavMesh (core/include/foldvr/core/navmesh/navmesh.h) validates a mesh
// and builds one of these; a package carries one (package.h).
#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace foldvr {

// An interior (shared) edge of M: where Step 2 puts a mass.
struct InteriorEdge {
    int v0 = -1, v1 = -1;        // endpoints; face0 traverses v0 -> v1 counter-clockwise
    int face0 = -1, face1 = -1;  // the two faces sharing it
};

// Area centroid of a quad (equal to the corner mean for parallelograms), relative to the first corner for
// precision.
glm::dvec2 quadCentroid(const std::array<glm::dvec2, 4>& corners);

class QuadMesh {
public:
    QuadMesh() = default;
    // Takes the arrays as they are; `interiorEdges` must list every edge shared by two quads. Throws
    // InputError(sourceName, ...) when an index is out of range, a coordinate is not finite, or an edge does not
    // join two quads that both have it (a package is checked this way before use; NavMesh has validated its own).
    QuadMesh(std::vector<glm::dvec2> vertices, std::vector<std::array<int, 4>> quads, std::vector<InteriorEdge> interiorEdges,
             double floorHeight, const std::string& sourceName = "navigation mesh");

    size_t vertexCount() const { return vertices_.size(); }
    size_t quadCount() const { return quads_.size(); }
    glm::dvec2 vertex(int v) const { return vertices_[size_t(v)]; }
    const std::vector<glm::dvec2>& vertices() const { return vertices_; }
    const std::array<int, 4>& quad(int f) const { return quads_[size_t(f)]; }  // counter-clockwise seen from +Y
    const std::vector<std::array<int, 4>>& quads() const { return quads_; }
    std::array<glm::dvec2, 4> corners(int f) const;
    glm::dvec2 centroid(int f) const { return centroids_[size_t(f)]; }
    const std::vector<int>& neighbours(int f) const { return neighbours_[size_t(f)]; }  // sharing an edge, ascending
    // The vertices sharing a quad with v (its edges and both diagonals), ascending: the graph the fog's distances
    // along M are measured on, built once since it is read every frame.
    const std::vector<int>& vertexNeighbours(int v) const { return vertexNeighbours_[size_t(v)]; }
    const std::vector<InteriorEdge>& interiorEdges() const { return interiorEdges_; }
    double floorHeight() const { return floorHeight_; }
    glm::dvec2 lo() const { return lo_; }  // top-view bounds
    glm::dvec2 hi() const { return hi_; }

private:
    std::vector<glm::dvec2> vertices_;
    std::vector<std::array<int, 4>> quads_;
    std::vector<InteriorEdge> interiorEdges_;
    std::vector<std::vector<int>> neighbours_;
    std::vector<std::vector<int>> vertexNeighbours_;
    std::vector<glm::dvec2> centroids_;
    double floorHeight_ = 0.0;
    glm::dvec2 lo_{0.0}, hi_{0.0};
};

// Per quad and side k (corner k -> k + 1), the index of the interior edge on that side in interiorEdges() order;
// -1 on M's boundary. How a quad's Bezier net reads the masses (bezier_map.h).
std::vector<std::array<int, 4>> interiorEdgeOfQuadSides(const QuadMesh& mesh);

}  // namespace foldvr
