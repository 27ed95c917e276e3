// Atlas step 1: nearly planar, edge-connected charts (atlas.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <vector>

#include <glm/geometric.hpp>

#include "atlas_internal.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr::atlas_detail {
namespace {

// Metres: vertices closer than this on every axis weld into one. Far below any modelled feature (0.1 mm) yet far
// above float round-off of coordinates of a few hundred metres (~3e-5 m at 256 m), so copies of a vertex split
// for UV or normal seams always weld.
constexpr double kWeldQuantum = 1e-4;

// A triangle whose height is below this fraction of its longest edge has no reliable normal (float round-off
// of its corners is of that order); it joins whichever chart reaches it and never seeds one.
constexpr double kDegenerateRelativeHeight = 1e-6;

// Triangles sharing one edge: all pairs are linked up to this many (ordinary edges have 2; a few more occur at
// non-manifold seams); larger fans are linked as a chain so adjacency stays linear in size.
constexpr size_t kMaxFanPairs = 8;

// One welded id per scene vertex: vertices sorted by quantised position, equal keys share an id.
std::vector<std::uint32_t> weldVertices(const Scene& scene) {
    const size_t n = scene.vertices.size();
    std::vector<std::array<std::int64_t, 3>> keys(n);
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3& p = scene.vertices[i].position;
        for (int a = 0; a < 3; ++a) keys[i][a] = std::llround(double(p[a]) / kWeldQuantum);
    }
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
    });
    std::vector<std::uint32_t> weld(n);
    std::uint32_t id = 0;
    for (size_t i = 0; i < n; ++i) {
        if (i > 0 && keys[order[i]] != keys[order[i - 1]]) ++id;
        weld[order[i]] = id;
    }
    return weld;
}

// Edge-adjacency of triangles on the welded mesh, as offsets + neighbour lists.
struct Adjacency {
    std::vector<std::uint32_t> start;  // triangleCount + 1
    std::vector<std::int32_t> neighbours;
};

Adjacency triangleAdjacency(const Scene& scene, const std::vector<std::uint32_t>& weld) {
    struct EdgeUse {
        std::uint32_t a, b;
        std::int32_t triangle;
    };
    const size_t triangles = scene.triangleCount();
    std::vector<EdgeUse> edges;
    edges.reserve(triangles * 3);
    for (size_t t = 0; t < triangles; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = weld[scene.indices[3 * t + k]], b = weld[scene.indices[3 * t + (k + 1) % 3]];
            if (a != b) edges.push_back({std::min(a, b), std::max(a, b), std::int32_t(t)});
        }
    std::sort(edges.begin(), edges.end(), [](const EdgeUse& x, const EdgeUse& y) {
        if (x.a != y.a) return x.a < y.a;
        if (x.b != y.b) return x.b < y.b;
        return x.triangle < y.triangle;
    });
    std::vector<std::pair<std::int32_t, std::int32_t>> links;  // both directions
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
        const size_t fan = j - i;
        for (size_t p = i; p < j; ++p)
            for (size_t q = p + 1; q < j; ++q) {
                if (fan > kMaxFanPairs && q != p + 1) break;
                if (edges[p].triangle == edges[q].triangle) continue;
                links.push_back({edges[p].triangle, edges[q].triangle});
                links.push_back({edges[q].triangle, edges[p].triangle});
            }
        i = j;
    }
    Adjacency adj;
    adj.start.assign(triangles + 1, 0);
    for (const auto& l : links) ++adj.start[l.first + 1];
    for (size_t t = 0; t < triangles; ++t) adj.start[t + 1] += adj.start[t];
    adj.neighbours.resize(links.size());
    std::vector<std::uint32_t> fill(adj.start.begin(), adj.start.end() - 1);
    for (const auto& l : links) adj.neighbours[fill[l.first]++] = l.second;
    return adj;
}

}  // namespace

glm::dvec3 triangleNormal(const Scene& scene, size_t t) {
    const glm::dvec3 a = scene.vertices[scene.indices[3 * t]].position;
    const glm::dvec3 b = scene.vertices[scene.indices[3 * t + 1]].position;
    const glm::dvec3 c = scene.vertices[scene.indices[3 * t + 2]].position;
    const glm::dvec3 cross = glm::cross(b - a, c - a);
    const double longest2 = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    const double twiceArea = glm::length(cross);
    // height = twiceArea / longest; degenerate when height <= k * longest.
    if (longest2 <= 0.0 || twiceArea <= kDegenerateRelativeHeight * longest2) return glm::dvec3(0.0);
    return cross / twiceArea;
}

void planeBasis(const glm::dvec3& normal, glm::dvec3& u, glm::dvec3& v) {
    // |n.y| below 0.9 (more than ~26 degrees from vertical): a wall-like plane, u = horizontal.
    if (std::abs(normal.y) < 0.9) {
        u = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), normal));
    } else {
        u = glm::normalize(glm::dvec3(1, 0, 0) - normal * normal.x);
    }
    v = glm::cross(normal, u);
}

ChartSet buildCharts(const Scene& scene, double coneDegrees) {
    const size_t triangles = scene.triangleCount();
    const std::vector<std::uint32_t> weld = weldVertices(scene);
    const Adjacency adj = triangleAdjacency(scene, weld);

    std::vector<glm::dvec3> normals(triangles);
    for (size_t t = 0; t < triangles; ++t) normals[t] = triangleNormal(scene, t);
    auto degenerate = [&](size_t t) { return normals[t] == glm::dvec3(0.0); };

    const double cosCone = std::cos(coneDegrees * std::numbers::pi / 180.0);
    ChartSet set;
    set.triangleChart.assign(triangles, -1);
    std::vector<std::int32_t> queue;
    // Seeds in triangle order (deterministic); the cone is measured from the seed, not from the neighbour, so a
    // slowly curving surface cannot drift into one chart that folds over itself.
    for (size_t seed = 0; seed < triangles; ++seed) {
        if (set.triangleChart[seed] >= 0 || degenerate(seed)) continue;
        const std::int32_t chart = std::int32_t(set.chartNormal.size());
        const glm::dvec3 seedNormal = normals[seed];
        set.chartNormal.push_back(seedNormal);
        set.triangleChart[seed] = chart;
        queue.assign(1, std::int32_t(seed));
        for (size_t head = 0; head < queue.size(); ++head) {
            const std::int32_t t = queue[head];
            for (std::uint32_t i = adj.start[t]; i < adj.start[t + 1]; ++i) {
                const std::int32_t n = adj.neighbours[i];
                if (set.triangleChart[n] >= 0) continue;
                if (!degenerate(n) && glm::dot(normals[n], seedNormal) < cosCone) continue;
                set.triangleChart[n] = chart;
                queue.push_back(n);
            }
        }
    }
    // Degenerate triangles no chart reached: one chart each (they end up with a texel of their own).
    for (size_t t = 0; t < triangles; ++t)
        if (set.triangleChart[t] < 0) {
            set.triangleChart[t] = std::int32_t(set.chartNormal.size());
            set.chartNormal.push_back(glm::dvec3(0, 1, 0));
        }

    // Triangles per chart, ascending within each chart.
    const size_t charts = set.chartNormal.size();
    set.chartStart.assign(charts + 1, 0);
    for (size_t t = 0; t < triangles; ++t) ++set.chartStart[set.triangleChart[t] + 1];
    for (size_t c = 0; c < charts; ++c) set.chartStart[c + 1] += set.chartStart[c];
    set.chartTriangles.resize(triangles);
    std::vector<std::uint32_t> fill(set.chartStart.begin(), set.chartStart.end() - 1);
    for (size_t t = 0; t < triangles; ++t) set.chartTriangles[fill[set.triangleChart[t]]++] = std::int32_t(t);
    return set;
}

}  // namespace foldvr::atlas_detail
