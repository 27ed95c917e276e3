// Quads within a geodesic radius along M (geodesic_quads.h): the faces drawn around the user, so that parts of the
// folding that overlap in P never show through each other. Dijkstra over face adjacency, centroid to centroid.
#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <glm/geometric.hpp>

#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {

std::vector<double> geodesicQuadDistances(const QuadMesh& navmesh, int startQuad, glm::dvec2 start, double radius) {
    const int n = int(navmesh.quadCount());
    std::vector<double> best(size_t(n), std::numeric_limits<double>::infinity());
    if (startQuad < 0 || startQuad >= n) return best;
    using Entry = std::pair<double, int>;  // (distance, quad); ties pop the lower quad first: deterministic
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    // The start quad always has its distance (the user stands in it), whatever the radius.
    best[size_t(startQuad)] = glm::length(start - navmesh.centroid(startQuad));
    open.push({best[size_t(startQuad)], startQuad});
    while (!open.empty()) {
        const auto [d, f] = open.top();
        open.pop();
        if (d > best[size_t(f)]) continue;
        const glm::dvec2 c = navmesh.centroid(f);
        for (const int g : navmesh.neighbours(f)) {
            const double dg = d + glm::length(navmesh.centroid(g) - c);
            if (dg <= radius && dg < best[size_t(g)]) {
                best[size_t(g)] = dg;
                open.push({dg, g});
            }
        }
    }
    return best;
}

std::vector<int> quadsWithinGeodesicRadius(const QuadMesh& navmesh, int startQuad, glm::dvec2 start, double radius) {
    const std::vector<double> d = geodesicQuadDistances(navmesh, startQuad, start, radius);
    std::vector<int> out;
    for (size_t f = 0; f < d.size(); ++f)
        if (d[f] < std::numeric_limits<double>::infinity()) out.push_back(int(f));
    return out;
}

std::vector<double> geodesicVertexDistances(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> best(mesh.vertexCount(), inf);
    if (startQuad < 0 || size_t(startQuad) >= mesh.quadCount()) return best;
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    for (const int v : mesh.quad(startQuad)) {
        const double d = glm::length(mesh.vertex(v) - start);
        if (d < best[size_t(v)]) best[size_t(v)] = d, open.push({d, v});
    }
    while (!open.empty()) {
        const auto [d, v] = open.top();
        open.pop();
        if (d > best[size_t(v)]) continue;
        for (const int w : mesh.vertexNeighbours(v)) {
            const double dw = d + glm::length(mesh.vertex(w) - mesh.vertex(v));
            if (dw <= radius && dw < best[size_t(w)]) {
                best[size_t(w)] = dw;
                open.push({dw, w});
            }
        }
    }
    for (double& d : best)
        if (d > radius) d = inf;
    return best;
}

double medianQuadDiagonal(const QuadMesh& mesh) {
    std::vector<double> diagonals;
    for (size_t f = 0; f < mesh.quadCount(); ++f) {
        const auto c = mesh.corners(int(f));
        diagonals.push_back(std::max(glm::length(c[2] - c[0]), glm::length(c[3] - c[1])));
    }
    double diagonal = 0.0;
    if (!diagonals.empty()) {
        std::nth_element(diagonals.begin(), diagonals.begin() + long(diagonals.size() / 2), diagonals.end());
        diagonal = diagonals[diagonals.size() / 2];
    }
    return diagonal;
}

FogBand fogBand(const QuadMesh& mesh, double geodesicRadius, double fogDistance) {
    const double diagonal = medianQuadDiagonal(mesh);
    FogBand band;
    if (!(fogDistance > 0.0)) return band;
    band.end = std::max(0.0, geodesicRadius - diagonal);
    band.start = std::max(0.0, band.end - fogDistance);
    return band;
}

double fogFactor(double distanceAlongMesh, const FogBand& band) {
    if (!(band.end > band.start)) return 0.0;
    const double x = std::clamp((distanceAlongMesh - band.start) / (band.end - band.start), 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

std::vector<glm::vec4> fogCornerDistances(const QuadMesh& mesh, const std::vector<double>& vertexDistances, double cap) {
    std::vector<glm::vec4> out(mesh.quadCount());
    for (size_t f = 0; f < mesh.quadCount(); ++f) {
        const auto& q = mesh.quad(int(f));
        for (int k = 0; k < 4; ++k) out[f][k] = float(std::min(cap, vertexDistances[size_t(q[size_t(k)])]));
    }
    return out;
}

std::vector<glm::vec4> fogCornerDistancesAround(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double geodesicRadius,
                                                const FogBand& band) {
    // Dijkstra to twice the radius: a drawn quad's far corners still get a distance. Beyond it a corner reads as
    // all fog (the band's end), not infinity.
    return fogCornerDistances(mesh, geodesicVertexDistances(mesh, startQuad, start, 2.0 * geodesicRadius), band.end);
}

std::vector<float> homeDistances(const QuadMesh& mesh, const std::vector<double>& vertexDistances, double radius) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<float> out(mesh.quadCount());
    for (size_t f = 0; f < mesh.quadCount(); ++f) {
        double d = inf;
        for (const int v : mesh.quad(int(f))) d = std::min(d, vertexDistances[size_t(v)]);
        out[f] = float(d > radius ? inf : d);
    }
    return out;
}

std::vector<float> homeDistancesAround(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius) {
    return homeDistances(mesh, geodesicVertexDistances(mesh, startQuad, start, radius), radius);
}

}  // namespace foldvr
