#pragma once
// The navigation mesh M: a quad mesh over the walkable floor plan at one floor height (docs/pipeline.md "Inputs").
// Top view: a 3D point (x, y, z) maps to the 2D point (x, z); faces are counter-clockwise seen from +Y.
// Topology lives in OpenMesh (core/src/navmesh/navmesh_topology.h, private to the navmesh sources); this header stays light
// so every module can include it.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {

// A polygon mesh exactly as read from (or written to) an OBJ file: 0-based indices, file order kept.
struct RawPolygonMesh {
    std::vector<glm::dvec3> vertices;
    std::vector<std::vector<int>> faces;
};

// Why a mesh is not a valid navigation mesh. One value per validation rule, so tests can target each.
enum class NavMeshProblem {
    Empty,                    // no faces
    NonFinite,                // a vertex coordinate is NaN, infinite or beyond 1e9 m (areas would overflow)
    BadIndex,                 // a face refers to a vertex that does not exist, or repeats one
    NotQuad,                  // a face with other than four vertices
    NotFlat,                  // vertex heights differ by more than NavMeshLimits::flatnessTolerance
    Degenerate,               // a quad with (near) zero area or a zero-length edge
    NonConvex,                // a quad that is not strictly convex in the top view
    WrongOrientation,         // a quad that is clockwise seen from +Y
    InconsistentOrientation,  // two faces traverse their shared edge in the same direction
    NonManifoldEdge,          // an edge shared by more than two faces
    NonManifoldVertex,        // faces around a vertex form more than one fan (see NavMeshLimits::allowPinchVertices)
    Disconnected,             // more than one connected piece
    Overlap,                  // two faces overlap in the top view (interiors intersect)
};
const char* toString(NavMeshProblem problem);

struct NavMeshIssue {
    NavMeshProblem problem;
    int face = -1;       // the face concerned, 0-based, or -1
    int otherFace = -1;  // the second face (overlap, orientation, non-manifold edge), or -1
    int vertex = -1;     // the vertex concerned, or -1
    std::string message; // one line, 1-based face and vertex numbers as in the OBJ file
};

struct NavMeshReport {
    std::vector<NavMeshIssue> issues;
    bool ok() const { return issues.empty(); }
    bool has(NavMeshProblem problem) const;
    // "ok", or the first issue's message followed by "(and N more problems)".
    std::string summary() const;
};

struct NavMeshLimits {
    double flatnessTolerance = 0.01;  // metres; the method is 2D at a single floor height
    double minEdgeLength = 1e-6;      // metres; shorter edges make a quad degenerate
    double minArea = 1e-8;            // square metres
    // Rasterised floor plans have "pinch" vertices where two cells touch only diagonally (the shared underworks
    // meshes have two each); they are allowed unless this is false, and then reported as NonManifoldVertex.
    bool allowPinchVertices = true;
};

// Checks every rule of NavMeshProblem. Robust predicates (CGAL) decide orientation, convexity and overlap.
NavMeshReport validateNavMesh(const RawPolygonMesh& mesh, const NavMeshLimits& limits = {});

// OBJ import/export ("v x y z", "f a b c d", with a/b/c/d possibly written as a/t/n; negative indices allowed).
// readObj throws InputError naming the file and the line for unreadable files or malformed lines.
// writeObj is atomic (see atomic_file.h) and keeps vertex and face order.
// Limits against hostile or mistaken files (docs/robustness.md). The largest shared navigation mesh has 3 200
// quads; a 0.25 m grid over a 250 x 250 m floor has 1 million, the default face limit.
struct ObjLimits {
    size_t maxVertices = 4'000'000;
    size_t maxFaces = 1'000'000;
    std::uint64_t maxFileBytes = std::uint64_t(1) << 30;  // 1 GiB: refused before reading
};
RawPolygonMesh readObj(const std::string& path, const ObjLimits& limits = {});
RawPolygonMesh parseObj(const std::string& text, const std::string& sourceName, const ObjLimits& limits = {});
void writeObj(const std::string& path, const RawPolygonMesh& mesh);
// The text writeObj writes (parseObj reads it back exactly); errors name `pathForErrors`.
std::string objText(const RawPolygonMesh& mesh, const std::string& pathForErrors);

struct NavMeshTopology;  // OpenMesh data; see core/src/navmesh/navmesh_topology.h

// A validated quad navigation mesh. Vertex and face indices are those of the source file (0-based).
class NavMesh {
public:
    // Validates and builds; throws InputError(sourceName, report.summary()) when invalid.
    static NavMesh fromRaw(const RawPolygonMesh& mesh, const std::string& sourceName, const NavMeshLimits& limits = {});
    static NavMesh load(const std::string& objPath, const NavMeshLimits& limits = {});
    void save(const std::string& objPath) const;  // atomic

    NavMesh(NavMesh&&) noexcept;
    NavMesh& operator=(NavMesh&&) noexcept;
    NavMesh(const NavMesh&);
    NavMesh& operator=(const NavMesh&);
    ~NavMesh();

    RawPolygonMesh toRaw() const;  // 3D vertices at the floor height, file order
    double floorHeight() const;    // mean vertex height

    size_t vertexCount() const;
    size_t faceCount() const;
    glm::dvec2 vertex(int v) const;                // top view (x, z)
    std::array<int, 4> faceVertices(int f) const;  // counter-clockwise seen from +Y
    glm::dvec2 faceCentroid(int f) const;
    double faceArea(int f) const;
    double walkableArea() const;                   // sum of face areas, square metres
    double boundaryLength() const;                 // metres of edges with one face (outline and holes)
    void bounds(glm::dvec2& lo, glm::dvec2& hi) const;

    std::vector<InteriorEdge> interiorEdges() const;  // in a deterministic order (by face0, then edge in face)
    std::vector<int> boundaryVertices() const;        // ascending
    std::vector<int> faceNeighbours(int f) const;     // faces sharing an edge with f, ascending
    // The face containing the top-view point p (points on a shared edge go to the lower face index), or -1.
    int locate(glm::dvec2 p) const;

    const NavMeshTopology& topology() const { return *topology_; }
    // The same mesh as plain arrays (runtime/include/foldvr/runtime/quad_mesh.h), for the Bezier map, tracking and the
    // runtime; built once (NavMesh is immutable).
    const QuadMesh& quadMesh() const { return *quadMesh_; }

private:
    NavMesh();
    std::unique_ptr<NavMeshTopology> topology_;
    std::shared_ptr<const QuadMesh> quadMesh_;  // shared by copies: immutable
};

}  // namespace foldvr
