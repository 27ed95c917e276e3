#include "foldvr/core/metrics/scene_distortion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "foldvr/core/redirection/mesh_search_cache.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

glm::dvec3 corner(const Scene& scene, size_t triangle, int k) {
    return glm::dvec3(scene.vertices[scene.indices[3 * triangle + size_t(k)]].position);
}

// Splits [0, n) into contiguous blocks, one per thread: each writes its own entries, so the result does not depend
// on the thread count.
void forBlocks(size_t n, const std::function<void(size_t, size_t)>& fn) {
    const size_t threads = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 8);
    if (n < 4096 || threads == 1) return fn(0, n);
    std::vector<std::thread> pool;
    const size_t block = (n + threads - 1) / threads;
    for (size_t b = 0; b < n; b += block) pool.emplace_back(fn, b, std::min(n, b + block));
    for (auto& t : pool) t.join();
}

// Points a block keeps mapped before it starts afresh (about 64 MB): memory stays bounded on huge scenes.
constexpr size_t kMaxMemoPoints = size_t(1) << 20;

double medianOf(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const size_t mid = (v.size() - 1) / 2;  // the lower median: exactly half or more of the entries are >= it
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(mid), v.end());
    return v[mid];
}

}  // namespace

std::vector<double> triangleDistortions(const Scene& scene, const TriangleMapFunction& map, double maxEdge) {
    constexpr int kMaxPieces = 64;  // per side: 4096 pieces bound the cost of a huge face (a skybox, terrain)
    const size_t n = scene.triangleCount();
    std::vector<double> out(n);
    forBlocks(n, [&](size_t begin, size_t end) {
        // Grid points by (exact top-view position, home): a point is a corner of up to six pieces, mostly of one
        // home, and a triangle's corners are those of its neighbours (the scene's shared vertices), so each is
        // mapped once per block. Keyed by the position's bits, so a hit returns what mapping it again would.
        std::unordered_map<PointHome, glm::dvec2, PointHomeHash> mapped;
        for (size_t t = begin; t < end; ++t) {
            if (mapped.size() > kMaxMemoPoints) mapped.clear();  // bounds a block's memory
            const glm::dvec3 p[3] = {corner(scene, t, 0), corner(scene, t, 1), corner(scene, t, 2)};
            auto top = [](const glm::dvec3& v) { return glm::dvec2(v.x, v.z); };
            double longest = 0.0;
            for (int k = 0; k < 3; ++k) longest = std::max(longest, glm::length(top(p[k]) - top(p[(k + 1) % 3])));
            const int cuts = maxEdge > 0.0 ? std::clamp(int(std::ceil(longest / maxEdge)), 1, kMaxPieces) : 1;
            // Barycentric grid point (i, j) of the n x n subdivision.
            auto at = [&](int i, int j) { return p[0] + (p[1] - p[0]) * (double(i) / cuts) + (p[2] - p[0]) * (double(j) / cuts); };
            const auto image = [&](int home, const glm::dvec3& v) {
                const auto [it, added] = mapped.try_emplace(PointHome{v.x, v.z, home});
                if (added) it->second = map.map(home, top(v));
                return it->second;
            };
            double sum = 0.0;
            size_t counted = 0;
            auto piece = [&](std::array<int, 2> ia, std::array<int, 2> ib, std::array<int, 2> ic) {
                const std::array<std::array<int, 2>, 3> grid{ia, ib, ic};
                glm::dvec3 v[3], q[3];
                for (int k = 0; k < 3; ++k) v[k] = at(grid[size_t(k)][0], grid[size_t(k)][1]);
                const int home = map.home((top(v[0]) + top(v[1]) + top(v[2])) / 3.0);
                for (int k = 0; k < 3; ++k) {
                    const glm::dvec2 m = image(home, v[k]);
                    q[k] = {m.x, v[k].y, m.y};
                }
                const double d = sorkineDistortion(v[0], v[1], v[2], q[0], q[1], q[2]);
                if (std::isfinite(d)) sum += d, ++counted;
            };
            for (int i = 0; i < cuts; ++i)
                for (int j = 0; i + j < cuts; ++j) {
                    piece({i, j}, {i + 1, j}, {i, j + 1});
                    if (i + j + 1 < cuts) piece({i + 1, j}, {i + 1, j + 1}, {i, j + 1});
                }
            out[t] = counted ? sum / double(counted) : std::numeric_limits<double>::infinity();
        }
    });
    return out;
}

TriangleMapFunction bezierTriangleMap(const BezierMap& map, MeshSearchCache* blends) {
    return {[&map](glm::dvec2 centroid) { return map.nearestQuad(centroid); },
            [&map, blends](int home, glm::dvec2 p) { return blends ? blends->mapFrom(map, home, p) : map.mapFrom(home, p); }};
}

TriangleMapFunction pointMap(std::function<glm::dvec2(glm::dvec2)> map) {
    return {[](glm::dvec2) { return 0; }, [map = std::move(map)](int, glm::dvec2 p) { return map(p); }};
}

std::vector<double> triangleFeatureDensity(const Atlas& atlas, const std::vector<float>& f, size_t triangleCount) {
    FOLDVR_CHECK(f.size() == atlas.texelTriangle.size(), "one f per atlas texel");
    std::vector<double> sum(triangleCount, 0.0);
    std::vector<size_t> count(triangleCount, 0);
    for (size_t i = 0; i < f.size(); ++i) {
        const std::int32_t t = atlas.texelTriangle[i];
        if (t < 0 || size_t(t) >= triangleCount) continue;
        sum[size_t(t)] += double(f[i]);
        ++count[size_t(t)];
    }
    for (size_t t = 0; t < triangleCount; ++t)
        if (count[t]) sum[t] /= double(count[t]);
    return sum;
}

DistortionStatistics statisticsOfTopHalf(const std::vector<double>& values, const std::vector<double>& key) {
    FOLDVR_CHECK(values.size() == key.size(), "one key per value");
    const double median = medianOf(key);
    std::vector<double> top;
    for (size_t i = 0; i < values.size(); ++i)
        if (key[i] >= median) top.push_back(values[i]);
    return distortionStatistics(top);
}

SceneDistortion measureSceneDistortion(const Scene& scene, const TriangleMapFunction& map, const Atlas& atlas,
                                       const std::vector<float>& f, double maxEdge) {
    SceneDistortion d;
    d.perTriangle = triangleDistortions(scene, map, maxEdge);
    d.density = triangleFeatureDensity(atlas, f, scene.triangleCount());
    d.all = distortionStatistics(d.perTriangle);
    d.highDetail = statisticsOfTopHalf(d.perTriangle, d.density);
    return d;
}

}  // namespace foldvr
