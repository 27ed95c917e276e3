#include "foldvr/core/features/viewpoints.h"

#include <algorithm>
#include <cmath>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

std::vector<glm::dvec3> sampleViewpoints(const NavMesh& navmesh, double spacing, double eyeHeight) {
    FOLDVR_CHECK(spacing > 0.0 && std::isfinite(spacing), "viewpoint spacing must be positive");
    glm::dvec2 lo, hi;
    navmesh.bounds(lo, hi);
    const double y = navmesh.floorHeight() + eyeHeight;
    const int nx = int(std::ceil((hi.x - lo.x) / spacing)), nz = int(std::ceil((hi.y - lo.y) / spacing));
    std::vector<glm::dvec3> points;
    std::vector<char> faceSeen(navmesh.faceCount(), 0);
    std::vector<char> cellHasPoint(size_t(std::max(nx, 0)) * size_t(std::max(nz, 0)), 0);
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            const glm::dvec2 p(lo.x + spacing * (i + 0.5), lo.y + spacing * (j + 0.5));
            const int face = navmesh.locate(p);
            if (face < 0) continue;
            faceSeen[face] = 1;
            cellHasPoint[size_t(j) * nx + i] = 1;
            points.emplace_back(p.x, y, p.y);
        }
    // A quad with no grid point on it gets its centre, unless its grid cell already has a viewpoint (within half a
    // spacing on each axis): otherwise a corridor narrower than the spacing would get one on every quad.
    for (size_t f = 0; f < navmesh.faceCount(); ++f) {
        if (faceSeen[f]) continue;
        const glm::dvec2 c = navmesh.faceCentroid(int(f));
        const int i = std::clamp(int((c.x - lo.x) / spacing), 0, nx - 1), j = std::clamp(int((c.y - lo.y) / spacing), 0, nz - 1);
        if (cellHasPoint[size_t(j) * nx + i]) continue;
        cellHasPoint[size_t(j) * nx + i] = 1;
        points.emplace_back(c.x, y, c.y);
    }
    return points;
}

}  // namespace foldvr
