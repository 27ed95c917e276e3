// NavMesh: a validated quad mesh kept in OpenMesh, with file order of vertices and faces preserved.
#include "foldvr/core/navmesh/navmesh.h"

#include <cmath>

#include <algorithm>

#include <glm/common.hpp>

#include "foldvr/runtime/errors.h"
#include "navmesh_topology.h"

namespace foldvr {

const char* toString(NavMeshProblem problem) {
    switch (problem) {
        case NavMeshProblem::Empty: return "empty";
        case NavMeshProblem::NonFinite: return "non-finite coordinate";
        case NavMeshProblem::BadIndex: return "bad vertex index";
        case NavMeshProblem::NotQuad: return "not a quad";
        case NavMeshProblem::NotFlat: return "not flat";
        case NavMeshProblem::Degenerate: return "degenerate face";
        case NavMeshProblem::NonConvex: return "non-convex face";
        case NavMeshProblem::WrongOrientation: return "clockwise face";
        case NavMeshProblem::InconsistentOrientation: return "inconsistent orientation";
        case NavMeshProblem::NonManifoldEdge: return "non-manifold edge";
        case NavMeshProblem::NonManifoldVertex: return "non-manifold vertex";
        case NavMeshProblem::Disconnected: return "disconnected";
        case NavMeshProblem::Overlap: return "overlapping faces";
    }
    return "unknown problem";
}

bool NavMeshReport::has(NavMeshProblem problem) const {
    return std::any_of(issues.begin(), issues.end(), [&](const NavMeshIssue& issue) { return issue.problem == problem; });
}

std::string NavMeshReport::summary() const {
    if (issues.empty()) return "ok";
    // Lead with a problem of the faces themselves: a disconnected piece is often only a consequence (two
    // overlapping quads that share no edge are also two pieces), so it is named first only when it is alone.
    const auto lead = std::find_if(issues.begin(), issues.end(),
                                   [](const NavMeshIssue& i) { return i.problem != NavMeshProblem::Disconnected; });
    std::string text = (lead != issues.end() ? *lead : issues.front()).message;
    if (issues.size() > 1) {
        const size_t more = issues.size() - 1;
        text += " (and " + std::to_string(more) + (more == 1 ? " more problem)" : " more problems)");
    }
    return text;
}

namespace {

using Mesh = NavMeshTopology::Mesh;

// The mean height, computed relative to the first vertex so that a perfectly flat file keeps its height exactly.
double meanHeight(const RawPolygonMesh& mesh) {
    if (mesh.vertices.empty()) return 0.0;
    const double reference = mesh.vertices.front().y;
    double sum = 0.0;
    for (const glm::dvec3& v : mesh.vertices) sum += v.y - reference;
    return reference + sum / double(mesh.vertices.size());
}

}  // namespace

NavMesh::NavMesh() = default;
NavMesh::NavMesh(NavMesh&&) noexcept = default;
NavMesh& NavMesh::operator=(NavMesh&&) noexcept = default;
NavMesh::~NavMesh() = default;
NavMesh::NavMesh(const NavMesh& other)
    : topology_(other.topology_ ? std::make_unique<NavMeshTopology>(*other.topology_) : nullptr), quadMesh_(other.quadMesh_) {}
NavMesh& NavMesh::operator=(const NavMesh& other) {
    if (this != &other) {
        topology_ = other.topology_ ? std::make_unique<NavMeshTopology>(*other.topology_) : nullptr;
        quadMesh_ = other.quadMesh_;
    }
    return *this;
}

NavMesh NavMesh::fromRaw(const RawPolygonMesh& raw, const std::string& sourceName, const NavMeshLimits& limits) {
    const NavMeshReport report = validateNavMesh(raw, limits);
    if (!report.ok()) throw InputError(sourceName, report.summary());

    NavMesh navMesh;
    navMesh.topology_ = std::make_unique<NavMeshTopology>();
    NavMeshTopology& t = *navMesh.topology_;
    t.floorY = meanHeight(raw);
    t.mesh.reserve(raw.vertices.size(), raw.vertices.size() + raw.faces.size(), raw.faces.size());
    for (const glm::dvec3& v : raw.vertices) t.mesh.add_vertex(Mesh::Point(v.x, t.floorY, v.z));

    t.lo = glm::dvec2(INFINITY);
    t.hi = glm::dvec2(-INFINITY);
    std::vector<Mesh::VertexHandle> corners(4);
    for (size_t f = 0; f < raw.faces.size(); ++f) {
        std::array<int, 4> face{};
        std::vector<glm::dvec2> polygon;
        for (int k = 0; k < 4; ++k) {
            face[k] = raw.faces[f][k];
            corners[k] = Mesh::VertexHandle(face[k]);
            const glm::dvec2 p(raw.vertices[face[k]].x, raw.vertices[face[k]].z);
            polygon.push_back(p);
            t.lo = glm::min(t.lo, p);
            t.hi = glm::max(t.hi, p);
        }
        const Mesh::FaceHandle handle = t.mesh.add_face(corners);
        // Validation rules out everything OpenMesh refuses (non-manifold, inconsistent orientation).
        FOLDVR_CHECK(handle.is_valid() && handle.idx() == int(f),
                     sourceName + ": OpenMesh refused face " + std::to_string(f + 1) + " of a validated mesh");
        t.faces.push_back(face);
        t.faceAreas.push_back(navmesh_detail::twiceSignedArea(polygon) / 2.0);
    }
    navmesh_detail::buildFaceGrid(t);
    std::vector<glm::dvec2> vertices(t.mesh.n_vertices());
    for (size_t v = 0; v < vertices.size(); ++v) vertices[v] = navMesh.vertex(int(v));
    navMesh.quadMesh_ = std::make_shared<const QuadMesh>(std::move(vertices), t.faces, navMesh.interiorEdges(), t.floorY, sourceName);
    return navMesh;
}

NavMesh NavMesh::load(const std::string& objPath, const NavMeshLimits& limits) {
    return fromRaw(readObj(objPath), objPath, limits);
}

void NavMesh::save(const std::string& objPath) const { writeObj(objPath, toRaw()); }

RawPolygonMesh NavMesh::toRaw() const {
    RawPolygonMesh raw;
    const Mesh& mesh = topology_->mesh;
    raw.vertices.reserve(mesh.n_vertices());
    for (const Mesh::VertexHandle v : mesh.vertices()) {
        const Mesh::Point& p = mesh.point(v);
        raw.vertices.emplace_back(p[0], p[1], p[2]);
    }
    for (const std::array<int, 4>& face : topology_->faces) raw.faces.emplace_back(face.begin(), face.end());
    return raw;
}

double NavMesh::floorHeight() const { return topology_->floorY; }
size_t NavMesh::vertexCount() const { return topology_->mesh.n_vertices(); }
size_t NavMesh::faceCount() const { return topology_->faces.size(); }

glm::dvec2 NavMesh::vertex(int v) const {
    FOLDVR_CHECK(v >= 0 && size_t(v) < vertexCount(), "vertex " + std::to_string(v) + " out of range");
    const Mesh::Point& p = topology_->mesh.point(Mesh::VertexHandle(v));
    return {p[0], p[2]};
}

std::array<int, 4> NavMesh::faceVertices(int f) const {
    FOLDVR_CHECK(f >= 0 && size_t(f) < faceCount(), "face " + std::to_string(f) + " out of range");
    return topology_->faces[size_t(f)];
}

glm::dvec2 NavMesh::faceCentroid(int f) const {
    const std::array<int, 4> face = faceVertices(f);
    return quadCentroid({vertex(face[0]), vertex(face[1]), vertex(face[2]), vertex(face[3])});
}

double NavMesh::faceArea(int f) const {
    FOLDVR_CHECK(f >= 0 && size_t(f) < faceCount(), "face " + std::to_string(f) + " out of range");
    return topology_->faceAreas[size_t(f)];
}

double NavMesh::walkableArea() const {
    double sum = 0.0;
    for (double area : topology_->faceAreas) sum += area;
    return sum;
}

double NavMesh::boundaryLength() const {
    // OpenMesh knows the boundary half-edges: sum their lengths in the top view.
    const auto& mesh = topology_->mesh;
    double sum = 0.0;
    for (const auto edge : mesh.edges())
        if (mesh.is_boundary(edge)) {
            const auto h = mesh.halfedge_handle(edge, 0);
            const auto a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
            sum += std::hypot(a[0] - b[0], a[2] - b[2]);
        }
    return sum;
}

void NavMesh::bounds(glm::dvec2& lo, glm::dvec2& hi) const {
    lo = topology_->lo;
    hi = topology_->hi;
}

std::vector<InteriorEdge> NavMesh::interiorEdges() const {
    const Mesh& mesh = topology_->mesh;
    std::vector<InteriorEdge> edges;
    for (size_t f = 0; f < faceCount(); ++f) {
        const std::array<int, 4>& face = topology_->faces[f];
        for (int k = 0; k < 4; ++k) {
            const int a = face[k], b = face[(k + 1) % 4];
            const Mesh::HalfedgeHandle h = mesh.find_halfedge(Mesh::VertexHandle(a), Mesh::VertexHandle(b));
            const Mesh::FaceHandle other = mesh.opposite_face_handle(h);
            if (other.is_valid() && other.idx() > int(f)) edges.push_back({a, b, int(f), other.idx()});
        }
    }
    return edges;
}

std::vector<int> NavMesh::boundaryVertices() const {
    const Mesh& mesh = topology_->mesh;
    std::vector<int> result;
    for (const Mesh::VertexHandle v : mesh.vertices())
        if (!mesh.is_isolated(v) && mesh.is_boundary(v)) result.push_back(v.idx());  // unused vertices bound nothing
    return result;
}

std::vector<int> NavMesh::faceNeighbours(int f) const {
    FOLDVR_CHECK(f >= 0 && size_t(f) < faceCount(), "face " + std::to_string(f) + " out of range");
    const Mesh& mesh = topology_->mesh;
    std::vector<int> result;
    for (const Mesh::FaceHandle g : mesh.ff_range(Mesh::FaceHandle(f))) result.push_back(g.idx());
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
}

}  // namespace foldvr
