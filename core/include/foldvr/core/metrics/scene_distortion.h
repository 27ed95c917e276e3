#pragma once
// View-independent distortion delta_g (docs/pipeline.md "Metrics", the paper's Table 2): Sorkine's measure of every VE
// triangle under the Step 2 map p -> p' (top view mapped, height kept), averaged and maximised over all triangles
// and over the high-detail ones: those whose feature density (the mean baked f over the triangle's atlas texels)
// is in the top 50 % (density >= the median, the same rule as the top-50 % sensitivity masses of Table 1).
#include <functional>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/metrics/distortion_metrics.h"

namespace foldvr {

class BezierMap;
struct Atlas;
struct Scene;

struct SceneDistortion {
    std::vector<double> perTriangle;  // delta_g per scene triangle (infinity where the triangle or image is degenerate)
    std::vector<double> density;      // feature density per scene triangle (mean f; 0 without texels)
    DistortionStatistics all;         // every triangle
    DistortionStatistics highDetail;  // density >= the median density
};

// How the top view of a triangle piece maps to its physical top view: the piece's home, chosen by its top-view
// centroid (the Bezier map: the quad of M nearest to it), and each corner mapped from that home. Corners the pieces
// of one triangle share are mapped once per home (a function of the home and the point only).
struct TriangleMapFunction {
    std::function<int(glm::dvec2 centroid)> home;
    std::function<glm::dvec2(int home, glm::dvec2 p)> map;
};
// A map that reads no home (an affine map in tests, a closed-form bend).
TriangleMapFunction pointMap(std::function<glm::dvec2(glm::dvec2)> map);

// delta_g of every triangle of `scene` under `map` (heights kept). A triangle whose longest top-view edge exceeds
// `maxEdge` metres (> 0; 0 = never) is cut into n x n equal pieces (n = ceil(longest / maxEdge), at most 64), as
// Step 3 tessellates faces before mapping them (redirection.h, maxTessellationEdge), and its delta_g is the mean over
// its pieces with an image (equal areas: the area-weighted mean over the triangle); infinity when none has one.
// Deterministic; runs on a few threads.
std::vector<double> triangleDistortions(const Scene& scene, const TriangleMapFunction& map, double maxEdge = 0.0);

// The Step 2 map as Step 3 applies it to a face piece drawn as a whole: every vertex mapped by BezierMap::mapFrom
// with the home quad nearest to the piece's centroid (so a piece is never torn across two regions).
// With `blends`, the searches beyond M are shared with the other foldings of that M (evaluate's), same values.
class MeshSearchCache;
TriangleMapFunction bezierTriangleMap(const BezierMap& map, MeshSearchCache* blends = nullptr);

// Mean f over each triangle's atlas texels (Atlas::texelTriangle), 0 for a triangle without texels. `f` has one
// float per atlas texel (FeatureMap::f).
std::vector<double> triangleFeatureDensity(const Atlas& atlas, const std::vector<float>& f, size_t triangleCount);

// distortionStatistics (distortion_metrics.h) of the entries whose `key` is >= the median key (the top 50 %).
DistortionStatistics statisticsOfTopHalf(const std::vector<double>& values, const std::vector<double>& key);

// All of the above at once.
SceneDistortion measureSceneDistortion(const Scene& scene, const TriangleMapFunction& map, const Atlas& atlas,
                                       const std::vector<float>& f, double maxEdge = 0.0);

}  // namespace foldvr
