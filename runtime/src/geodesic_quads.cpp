// Quads within a geodesic radius along M (geodesic_quads.h): the faces drawn around the user, so that parts of the
// folding that overlap in P never show through each other. Dijkstra over face adjacency, centroid to centroid.
#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <glm/geometric.hpp>

#include "foldvr/geodesic_quads.h"
#include "foldvr/quad_mesh.h"

namespace foldvr {

std::vector<int> quadsWithinGeodesicRadius(const QuadMesh& navmesh, int startQuad, glm::dvec2 start, double radius) {
    const int n = int(navmesh.quadCount());
    if (startQuad < 0 || startQuad >= n) return {};
    std::vector<double> best(size_t(n), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;  // (distance, quad); ties pop the lower quad first: deterministic
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    // The start quad is always drawn (the user stands in it), whatever the radius.
    best[size_t(startQuad)] = glm::length(start - navmesh.centroid(startQuad));
    open.push({best[size_t(startQuad)], startQuad});
    std::vector<int> out{startQuad};
    std::vector<char> settled(size_t(n), 0);
    while (!open.empty()) {
        const auto [d, f] = open.top();
        open.pop();
        if (settled[size_t(f)] || d > best[size_t(f)]) continue;
        settled[size_t(f)] = 1;
        if (f != startQuad) out.push_back(f);
        const glm::dvec2 c = navmesh.centroid(f);
        for (const int g : navmesh.neighbours(f)) {
            const double dg = d + glm::length(navmesh.centroid(g) - c);
            if (dg <= radius && dg < best[size_t(g)]) {
                best[size_t(g)] = dg;
                open.push({dg, g});
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace foldvr
