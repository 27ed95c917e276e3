#include "foldvr/core/metrics/scene_distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <thread>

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
        for (size_t t = begin; t < end; ++t) {
            const glm::dvec3 p[3] = {corner(scene, t, 0), corner(scene, t, 1), corner(scene, t, 2)};
            auto top = [](const glm::dvec3& v) { return glm::dvec2(v.x, v.z); };
            double longest = 0.0;
            for (int k = 0; k < 3; ++k) longest = std::max(longest, glm::length(top(p[k]) - top(p[(k + 1) % 3])));
            const int cuts = maxEdge > 0.0 ? std::clamp(int(std::ceil(longest / maxEdge)), 1, kMaxPieces) : 1;
            // Barycentric grid point (i, j) of the n x n subdivision.
            auto at = [&](int i, int j) { return p[0] + (p[1] - p[0]) * (double(i) / cuts) + (p[2] - p[0]) * (double(j) / cuts); };
            double sum = 0.0;
            size_t counted = 0;
            auto piece = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
                const glm::dvec2 centroid = (top(a) + top(b) + top(c)) / 3.0;
                glm::dvec3 q[3];
                const glm::dvec3* v[3] = {&a, &b, &c};
                for (int k = 0; k < 3; ++k) {
                    const glm::dvec2 m = map(centroid, top(*v[k]));
                    q[k] = {m.x, v[k]->y, m.y};
                }
                const double d = sorkineDistortion(a, b, c, q[0], q[1], q[2]);
                if (std::isfinite(d)) sum += d, ++counted;
            };
            for (int i = 0; i < cuts; ++i)
                for (int j = 0; i + j < cuts; ++j) {
                    piece(at(i, j), at(i + 1, j), at(i, j + 1));
                    if (i + j + 1 < cuts) piece(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                }
            out[t] = counted ? sum / double(counted) : std::numeric_limits<double>::infinity();
        }
    });
    return out;
}

TriangleMapFunction bezierTriangleMap(const BezierMap& map) {
    return [&map](glm::dvec2 centroid, glm::dvec2 p) { return map.mapFrom(map.nearestQuad(centroid), p); };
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
