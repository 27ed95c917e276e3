#pragma once
// Small packages with known answers for the runtime tests: a grid of 1 m quads folded by a rigid motion (so the map,
// its Jacobian and the tracking are that motion exactly), with a feature buffer and an atlas of a few texels.
#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "foldvr/runtime/package.h"

namespace foldvr::test {

struct RigidMotion {
    double angle = 0.0;  // radians, counter-clockwise in (x, z)
    glm::dvec2 translation{0.0};
    glm::dvec2 operator()(glm::dvec2 p) const {
        const double c = std::cos(angle), s = std::sin(angle);
        return glm::dvec2(c * p.x - s * p.y, s * p.x + c * p.y) + translation;
    }
};

// columns x rows quads of 1 m, x in [0, columns], z in [0, rows]; quads counter-clockwise seen from +Y.
inline QuadMesh gridQuadMesh(int columns, int rows, double floor = 0.0) {
    std::vector<glm::dvec2> vertices;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= columns; ++i) vertices.emplace_back(i, j);
    auto at = [&](int i, int j) { return j * (columns + 1) + i; };
    std::vector<std::array<int, 4>> quads;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) quads.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    // Interior edges: each directed edge a -> b of a face, met again as b -> a in its neighbour.
    std::map<std::pair<int, int>, int> directed;
    for (size_t f = 0; f < quads.size(); ++f)
        for (int k = 0; k < 4; ++k) directed[{quads[f][size_t(k)], quads[f][size_t((k + 1) % 4)]}] = int(f);
    std::vector<InteriorEdge> edges;
    for (size_t f = 0; f < quads.size(); ++f)
        for (int k = 0; k < 4; ++k) {
            const int a = quads[f][size_t(k)], b = quads[f][size_t((k + 1) % 4)];
            const auto other = directed.find({b, a});
            if (other != directed.end() && int(f) < other->second) edges.push_back({a, b, int(f), other->second});
        }
    return QuadMesh(std::move(vertices), std::move(quads), std::move(edges), floor, "test grid");
}

// M folded by `fold` (a top-view map): the folded vertices and interior-edge midpoints (the masses), in the order a
// BezierMap and a Package take them.
struct Folded {
    std::vector<glm::dvec2> vertices, midpoints;
};
template <class Fold> Folded foldedBy(const QuadMesh& mesh, Fold fold) {
    Folded out;
    for (const glm::dvec2& v : mesh.vertices()) out.vertices.push_back(fold(v));
    for (const InteriorEdge& e : mesh.interiorEdges()) out.midpoints.push_back(fold(0.5 * (mesh.vertex(e.v0) + mesh.vertex(e.v1))));
    return out;
}

// A package of the grid folded by `motion`; TB covers the grid plus 1 m with density rising along x (f = x / 4),
// an atlas of one 4 x 4 page, and `triangles` scene triangles homed in quad t % quadCount.
inline Package rigidPackage(int columns, int rows, const RigidMotion& motion, size_t triangles = 6) {
    Package p;
    p.info.space = {glm::dvec2(-2, -2), glm::dvec2(-2, 2), glm::dvec2(2, 2), glm::dvec2(2, -2)};
    p.info.sceneFingerprint = "0123456789abcdef";
    p.info.navmeshFingerprint = p.info.bakeFingerprint = p.info.foldFingerprint = "fedcba9876543210";
    p.mesh = gridQuadMesh(columns, rows);
    Folded folded = foldedBy(p.mesh, motion);
    p.foldedVertices = std::move(folded.vertices);
    p.foldedMidpoints = std::move(folded.midpoints);
    FeatureBuffer& tb = p.featureBuffer;
    tb.texelSize = 0.1;
    tb.origin = glm::dvec2(-1.0);
    tb.width = int(std::lround((columns + 2) / tb.texelSize));
    tb.height = int(std::lround((rows + 2) / tb.texelSize));
    for (int y = 0; y < tb.height; ++y)
        for (int x = 0; x < tb.width; ++x) tb.topView.push_back(float((tb.origin.x + (x + 0.5) * tb.texelSize) / 4.0));
    p.atlasPageSize = 4;
    p.atlasPageCount = 1;
    p.atlasTexelsPerMetre = 10.0;
    for (int i = 0; i < 16; ++i) p.atlasF.push_back(float(i) / 16.0f);
    for (size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) p.cornerAtlasUv.emplace_back(0.1f * float(k), 0.2f, 0.0f);
        p.triangleHome.push_back(std::int32_t(t % p.mesh.quadCount()));
    }
    p.manifest = "{\"format\": \"foldvr-package\"}\n";
    return p;
}

}  // namespace foldvr::test
