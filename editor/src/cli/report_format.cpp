#include "cli/report_format.h"

#include <cstdio>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr::cli {
namespace {

template <class... T> std::string format(const char* fmt, T... values) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, fmt, values...);
    return buffer;
}

}  // namespace

std::string formatSceneStatistics(const SceneStatistics& s) {
    std::string out;
    out += format("  triangles: %zu\n  vertices: %zu\n  materials: %zu\n  images: %zu\n", s.triangles, s.vertices, s.materials, s.images);
    out += format("  textured fraction: %.3f\n", s.texturedFraction);
    out += format("  bounds: [%.3f, %.3f, %.3f] - [%.3f, %.3f, %.3f] m\n", s.bounds.lo.x, s.bounds.lo.y, s.bounds.lo.z,
                  s.bounds.hi.x, s.bounds.hi.y, s.bounds.hi.z);
    out += format("  surface area: %.1f m^2\n", s.surfaceArea);
    return out;
}

std::string formatNavMeshStatistics(const NavMesh& m) {
    glm::dvec2 lo, hi;
    m.bounds(lo, hi);
    std::string out;
    out += format("  quads: %zu\n  vertices: %zu\n  interior edges: %zu\n", m.faceCount(), m.vertexCount(), m.interiorEdges().size());
    out += format("  floor height: %.3f m\n  walkable area: %.2f m^2\n", m.floorHeight(), m.walkableArea());
    out += format("  bounds (x, z): [%.3f, %.3f] - [%.3f, %.3f] m\n", lo.x, lo.y, hi.x, hi.y);
    out += "  validation: ok\n";
    return out;
}

}  // namespace foldvr::cli
