#include "foldvr/runtime/quad_mesh.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "foldvr/runtime/errors.h"

namespace foldvr {

glm::dvec2 quadCentroid(const std::array<glm::dvec2, 4>& corners) {
    const glm::dvec2 origin = corners[0];
    glm::dvec2 weighted(0.0);
    double twiceArea = 0.0;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec2 a = corners[size_t(k)] - origin, b = corners[size_t((k + 1) % 4)] - origin;
        const double cross = a.y * b.x - a.x * b.y;
        weighted += (a + b) * cross;
        twiceArea += cross;
    }
    return origin + weighted / (3.0 * twiceArea);
}

QuadMesh::QuadMesh(std::vector<glm::dvec2> vertices, std::vector<std::array<int, 4>> quads, std::vector<InteriorEdge> interiorEdges,
                   double floorHeight, const std::string& sourceName)
    : vertices_(std::move(vertices)), quads_(std::move(quads)), interiorEdges_(std::move(interiorEdges)), floorHeight_(floorHeight) {
    if (quads_.empty()) throw InputError(sourceName, "the navigation mesh has no quads");
    if (!std::isfinite(floorHeight_)) throw InputError(sourceName, "the floor height is not finite");
    lo_ = glm::dvec2(INFINITY);
    hi_ = glm::dvec2(-INFINITY);
    for (const glm::dvec2& v : vertices_)
        if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw InputError(sourceName, "a navigation-mesh vertex is not finite");
    const int vertexCount = int(vertices_.size()), quadCount = int(quads_.size());
    for (size_t f = 0; f < quads_.size(); ++f)
        for (const int v : quads_[f])
            if (v < 0 || v >= vertexCount)
                throw InputError(sourceName, "quad " + std::to_string(f + 1) + " refers to vertex " + std::to_string(v + 1) + " of " +
                                                 std::to_string(vertexCount));
    for (const std::array<int, 4>& q : quads_)  // bounds of the vertices quads use
        for (const int v : q) {
            lo_ = glm::min(lo_, vertices_[size_t(v)]);
            hi_ = glm::max(hi_, vertices_[size_t(v)]);
        }
    neighbours_.assign(quads_.size(), {});
    auto hasEdge = [&](int f, int a, int b) {
        const std::array<int, 4>& q = quads_[size_t(f)];
        for (int k = 0; k < 4; ++k) {
            const int x = q[size_t(k)], y = q[size_t((k + 1) % 4)];
            if ((x == a && y == b) || (x == b && y == a)) return true;
        }
        return false;
    };
    for (const InteriorEdge& e : interiorEdges_) {
        if (e.face0 < 0 || e.face0 >= quadCount || e.face1 < 0 || e.face1 >= quadCount || e.face0 == e.face1 ||
            !hasEdge(e.face0, e.v0, e.v1) || !hasEdge(e.face1, e.v0, e.v1))
            throw InputError(sourceName, "an interior edge does not join two quads that share it");
        neighbours_[size_t(e.face0)].push_back(e.face1);
        neighbours_[size_t(e.face1)].push_back(e.face0);
    }
    for (std::vector<int>& n : neighbours_) {
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
    }
    centroids_.resize(quads_.size());
    for (size_t f = 0; f < quads_.size(); ++f) centroids_[f] = quadCentroid(corners(int(f)));
    vertexNeighbours_.assign(vertices_.size(), {});
    for (const std::array<int, 4>& q : quads_)
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                if (a != b) vertexNeighbours_[size_t(q[size_t(a)])].push_back(q[size_t(b)]);
    for (std::vector<int>& n : vertexNeighbours_) {
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
    }
}

std::array<glm::dvec2, 4> QuadMesh::corners(int f) const {
    const std::array<int, 4>& q = quads_[size_t(f)];
    return {vertices_[size_t(q[0])], vertices_[size_t(q[1])], vertices_[size_t(q[2])], vertices_[size_t(q[3])]};
}

std::vector<std::array<int, 4>> interiorEdgeOfQuadSides(const QuadMesh& mesh) {
    std::vector<std::array<int, 4>> out(mesh.quadCount(), {-1, -1, -1, -1});
    const std::vector<InteriorEdge>& edges = mesh.interiorEdges();
    for (size_t e = 0; e < edges.size(); ++e)
        for (int face : {edges[e].face0, edges[e].face1}) {
            const std::array<int, 4>& vs = mesh.quad(face);
            for (int k = 0; k < 4; ++k) {
                const int a = vs[size_t(k)], b = vs[size_t((k + 1) % 4)];
                if ((a == edges[e].v0 && b == edges[e].v1) || (a == edges[e].v1 && b == edges[e].v0)) out[size_t(face)][size_t(k)] = int(e);
            }
        }
    return out;
}

}  // namespace foldvr
