#include "foldvr/core/metrics/distortion_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// The triangle's edge vectors in an orthonormal frame of its own plane, as the columns of a 2x2 matrix.
bool planarEdges(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, glm::dmat2& edges) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const double l1 = glm::length(e1);
    const glm::dvec3 n = glm::cross(e1, e2);
    if (l1 <= 0.0 || glm::length(n) <= 1e-14 * l1 * l1) return false;
    const glm::dvec3 u = e1 / l1, v = glm::normalize(glm::cross(n, e1));
    edges = glm::dmat2(glm::dvec2(l1, 0.0), glm::dvec2(glm::dot(e2, u), glm::dot(e2, v)));
    return true;
}

}  // namespace

bool affineSingularValues(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& a2,
                          const glm::dvec3& b2, const glm::dvec3& c2, SingularValues& out) {
    glm::dmat2 before, after;
    if (!planarEdges(a, b, c, before) || !planarEdges(a2, b2, c2, after)) return false;
    // J maps the source's local edges onto the image's; only its singular values matter (frames are arbitrary).
    const glm::dmat2 j = after * glm::inverse(before);
    // Singular values of a 2x2 matrix in closed form: from the eigenvalues of J^T J.
    const double p = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
    const double det = std::abs(glm::determinant(j));
    const double root = std::sqrt(std::max(0.0, p * p / 4.0 - det * det));
    out.largest = std::sqrt(p / 2.0 + root);
    out.smallest = std::sqrt(std::max(0.0, p / 2.0 - root));
    return out.smallest > 0.0;
}

double sorkineDistortion(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& a2,
                         const glm::dvec3& b2, const glm::dvec3& c2) {
    SingularValues s;
    if (!affineSingularValues(a, b, c, a2, b2, c2, s)) return std::numeric_limits<double>::infinity();
    return std::max(s.largest, 1.0 / s.smallest);
}

double stretchDistortion(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& a2,
                         const glm::dvec3& b2, const glm::dvec3& c2) {
    SingularValues s;
    if (!affineSingularValues(a, b, c, a2, b2, c2, s)) return std::numeric_limits<double>::infinity();
    return s.largest / s.smallest;
}

DistortionStatistics distortionStatistics(const std::vector<double>& values) {
    DistortionStatistics s;
    for (const double d : values) {
        ++s.triangles;
        if (!std::isfinite(d)) {
            ++s.degenerate;
            continue;
        }
        s.average += d;
        s.maximum = std::max(s.maximum, d);
    }
    if (s.triangles > s.degenerate) s.average /= double(s.triangles - s.degenerate);
    return s;
}

DistortionStatistics navMeshDistortion(const NavMesh& navmesh, const std::vector<glm::dvec2>& folded) {
    FOLDVR_CHECK(folded.size() == navmesh.vertexCount(), "one folded position per vertex of M");
    const double y = navmesh.floorHeight();
    auto at = [&](glm::dvec2 p) { return glm::dvec3(p.x, y, p.y); };
    std::vector<double> perTriangle;
    for (size_t f = 0; f < navmesh.faceCount(); ++f) {
        const auto q = navmesh.faceVertices(int(f));
        for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}})
            perTriangle.push_back(sorkineDistortion(at(navmesh.vertex(t[0])), at(navmesh.vertex(t[1])), at(navmesh.vertex(t[2])),
                                                    at(folded[size_t(t[0])]), at(folded[size_t(t[1])]), at(folded[size_t(t[2])])));
    }
    return distortionStatistics(perTriangle);
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double at = q * double(v.size() - 1);
    const size_t lo = size_t(std::floor(at)), hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (at - double(lo)) * (v[hi] - v[lo]);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(mid), v.end());
    if (v.size() % 2 == 1) return v[mid];
    const double upper = v[mid];
    return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + std::ptrdiff_t(mid)));
}

}  // namespace foldvr
