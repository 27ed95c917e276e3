// Eq. 1 on OpenMesh: the welded triangle mesh gives one-rings and area-weighted normals directly.
#include "foldvr/core/features/geometric_detail.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace foldvr {
namespace {

using WeldedMesh = OpenMesh::TriMesh_ArrayKernelT<>;

struct PositionKey {
    std::int64_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        return size_t(k.x * 73856093ll) ^ size_t(k.y * 19349663ll) ^ size_t(k.z * 83492791ll);
    }
};

// Maps every scene vertex to one welded position index.
std::vector<int> weldByPosition(const Scene& scene, double tolerance, std::vector<glm::dvec3>& positions) {
    std::unordered_map<PositionKey, int, PositionHash> index;
    std::vector<int> weldOf(scene.vertices.size());
    for (size_t v = 0; v < scene.vertices.size(); ++v) {
        const glm::dvec3 p = scene.vertices[v].position;
        const PositionKey key{std::llround(p.x / tolerance), std::llround(p.y / tolerance), std::llround(p.z / tolerance)};
        auto [it, inserted] = index.try_emplace(key, int(positions.size()));
        if (inserted) positions.push_back(p);
        weldOf[v] = it->second;
    }
    return weldOf;
}

double percentileOf(std::vector<double> values, double percentile) {
    if (values.empty()) return 0.0;
    const size_t k = std::min(values.size() - 1, size_t(std::floor(percentile / 100.0 * double(values.size() - 1) + 0.5)));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

}  // namespace

GeometricDetail computeGeometricDetail(const Scene& scene, const GeometricDetailOptions& options) {
    GeometricDetail result;
    std::vector<glm::dvec3> positions;
    const std::vector<int> weldOf = weldByPosition(scene, options.weldTolerance, positions);
    result.weldedVertices = positions.size();

    WeldedMesh mesh;
    std::vector<WeldedMesh::VertexHandle> handles(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) handles[i] = mesh.add_vertex(WeldedMesh::Point(positions[i].x, positions[i].y, positions[i].z));
    // OpenMesh refuses faces that would make an edge non-manifold (game maps duplicate two-sided walls with reversed
    // winding); those faces are left out of the one-rings and their vertices take g from their welded position.
    omerr().disable();  // silence OpenMesh's per-face complaints; they are counted instead
    for (size_t t = 0; t + 2 < scene.indices.size(); t += 3) {
        const int a = weldOf[scene.indices[t]], b = weldOf[scene.indices[t + 1]], c = weldOf[scene.indices[t + 2]];
        if (a == b || b == c || a == c) {
            ++result.facesOutsideManifold;
            continue;
        }
        if (!mesh.add_face(handles[a], handles[b], handles[c]).is_valid()) ++result.facesOutsideManifold;
    }
    omerr().enable();

    // Area-weighted vertex normals: the sum of unnormalised face normals (twice the area times the unit normal).
    std::vector<glm::dvec3> normal(positions.size(), glm::dvec3(0.0));
    for (auto f : mesh.faces()) {
        auto fv = mesh.fv_iter(f);
        const int i0 = fv->idx(), i1 = (++fv)->idx(), i2 = (++fv)->idx();
        const glm::dvec3 n = glm::cross(positions[i1] - positions[i0], positions[i2] - positions[i0]);
        normal[i0] += n;
        normal[i1] += n;
        normal[i2] += n;
    }
    for (glm::dvec3& n : normal) {
        const double len = glm::length(n);
        n = len > 0.0 ? n / len : glm::dvec3(0.0);
    }

    std::vector<double> raw(positions.size(), 0.0);
    for (auto v : mesh.vertices()) {
        const int i = v.idx();
        if (glm::length(normal[i]) == 0.0) continue;
        double sum = 0.0;
        int count = 0;
        for (auto n : mesh.vv_range(v)) {
            const int j = n.idx();
            if (glm::length(normal[j]) == 0.0) continue;
            const double angle = std::acos(std::clamp(glm::dot(normal[i], normal[j]), -1.0, 1.0));
            sum += angle / std::max(glm::length(positions[j] - positions[i]), options.minEdgeLength);
            ++count;
        }
        raw[i] = count ? sum / count : 0.0;
    }

    std::vector<double> nonZero;
    for (double r : raw)
        if (r > 0.0) nonZero.push_back(r);
    // The percentile over vertices with some detail: on mostly flat scenes a percentile over all vertices would be 0.
    result.normaliser = percentileOf(nonZero, options.percentile);
    result.perVertex.resize(scene.vertices.size(), 0.0f);
    if (result.normaliser > 0.0)
        for (size_t v = 0; v < scene.vertices.size(); ++v)
            result.perVertex[v] = float(std::clamp(raw[weldOf[v]] / result.normaliser, 0.0, 1.0));
    return result;
}

}  // namespace foldvr
