// Cuts scene triangles for the redirected scene (redirection.h, tessellateForRedirection): longest-edge bisection
// in the top view until no edge is longer than the limit, sharing each cut edge's midpoint between the triangles
// that use that edge, so the cut stays conforming (no T-junction can open into a crack once the map bends it).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {

namespace {

double topViewLength(const SceneVertex& a, const SceneVertex& b) {
    return std::hypot(double(a.position.x) - b.position.x, double(a.position.z) - b.position.z);
}

SceneVertex midpoint(const SceneVertex& a, const SceneVertex& b) {
    SceneVertex m;
    m.position = 0.5f * (a.position + b.position);
    m.uv = 0.5f * (a.uv + b.uv);
    const glm::vec3 n = a.normal + b.normal;
    const float length = glm::length(n);
    m.normal = length > 1e-12f ? n / length : a.normal;  // opposite normals: keep one rather than divide by 0
    return m;
}

class Cutter {
public:
    Cutter(const Scene& scene, double maxEdge, size_t maxPieces, TessellatedTriangles& out)
        : maxEdge_(maxEdge), maxPieces_(maxPieces), out_(out) {
        out_.vertices = scene.vertices;
    }

    void cut(std::uint32_t a, std::uint32_t b, std::uint32_t c, int range, std::uint32_t sceneTriangle) {
        sceneTriangle_ = sceneTriangle;
        stack_.assign(1, {a, b, c});
        size_t pieces = 1;  // emitted + waiting
        bool capped = false;
        while (!stack_.empty()) {
            const auto [v0, v1, v2] = stack_.back();
            stack_.pop_back();
            const std::uint32_t v[3] = {v0, v1, v2};
            // Longest edge k: from v[k] to v[k + 1]. Ties go to the lowest k (any choice keeps the cut conforming:
            // only edges over the limit are cut, and always at their midpoint).
            int longest = 0;
            double length[3];
            for (int k = 0; k < 3; ++k) length[k] = topViewLength(out_.vertices[v[k]], out_.vertices[v[(k + 1) % 3]]);
            for (int k = 1; k < 3; ++k)
                if (length[k] > length[longest]) longest = k;
            if (length[longest] <= maxEdge_ || pieces >= maxPieces_) {
                capped |= length[longest] > maxEdge_;
                emit(v[0], v[1], v[2], range);
                continue;
            }
            const std::uint32_t p = v[longest], q = v[(longest + 1) % 3], r = v[(longest + 2) % 3];
            const std::uint32_t m = midpointOf(p, q);
            // Both halves keep the winding of (p, q, r).
            stack_.push_back({m, q, r});
            stack_.push_back({p, m, r});
            ++pieces;
        }
        if (capped) ++out_.capped;
    }

private:
    void emit(std::uint32_t a, std::uint32_t b, std::uint32_t c, int range) {
        out_.indices.insert(out_.indices.end(), {a, b, c});
        out_.rangeOfTriangle.push_back(range);
        out_.sceneTriangleOfTriangle.push_back(sceneTriangle_);
    }
    // One midpoint per edge (unordered pair of vertex indices), whichever triangle cuts it first.
    std::uint32_t midpointOf(std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
        const auto [it, added] = midpoints_.try_emplace(key, std::uint32_t(out_.vertices.size()));
        if (added) {
            FOLDVR_CHECK(out_.vertices.size() < UINT32_MAX, "tessellation: more vertices than 32-bit indices hold");
            // From the lower index to the higher, so both triangles of the edge get the same bits.
            out_.vertices.push_back(midpoint(out_.vertices[std::min(a, b)], out_.vertices[std::max(a, b)]));
        }
        return it->second;
    }

    double maxEdge_;
    size_t maxPieces_;
    std::uint32_t sceneTriangle_ = 0;  // of the triangle being cut
    TessellatedTriangles& out_;
    std::vector<std::array<std::uint32_t, 3>> stack_;
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints_;
};

}  // namespace

TessellatedTriangles tessellateForRedirection(const Scene& scene, double maxEdge, size_t maxPieces) {
    FOLDVR_CHECK(maxEdge > 0.0 && std::isfinite(maxEdge), "tessellation: the edge limit must be positive");
    FOLDVR_CHECK(maxPieces >= 1, "tessellation: at least one piece per triangle");
    TessellatedTriangles out;
    Cutter cutter(scene, maxEdge, maxPieces, out);
    for (size_t r = 0; r < scene.ranges.size(); ++r) {
        const DrawRange& range = scene.ranges[r];
        for (std::uint32_t i = 0; i + 3 <= range.indexCount; i += 3) {
            const std::uint32_t* t = &scene.indices[range.firstIndex + i];
            cutter.cut(t[0], t[1], t[2], int(r), (range.firstIndex + i) / 3);
        }
    }
    return out;
}

double maxTessellationEdge(const QuadMesh& navmesh) {
    std::vector<double> longest;
    for (size_t f = 0; f < navmesh.quadCount(); ++f) {
        const auto c = navmesh.corners(int(f));
        double l = 0.0;
        for (int k = 0; k < 4; ++k) l = std::max(l, glm::length(c[size_t(k)] - c[size_t((k + 1) % 4)]));
        longest.push_back(l);
    }
    if (longest.empty()) return 1.0;  // no quads: nothing to follow; any positive limit
    std::nth_element(longest.begin(), longest.begin() + longest.size() / 2, longest.end());
    return longest[longest.size() / 2];
}

}  // namespace foldvr
