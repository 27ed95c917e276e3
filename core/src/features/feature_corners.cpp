// Corners C of one view: intersections of two Hough segments whose directions are at a right angle in 3D.
//
// A right angle in the scene can project to any image angle, so each segment is unprojected near the intersection
// with the depth image: points sampled along it (skipping the pixels at the intersection itself, which belong to
// either line, pixels with no geometry and depth discontinuities) give a 3D direction, and the angle between the
// two 3D directions decides. Across a silhouette the nearer of the pixels beside the segment is used, because the
// occluding surface owns the edge.
//
// Also computeViewLayers, which chains the per-view stages.
//
// Measured (Release, fastest of 20 runs on the shared 2-core build machine, FeatureLayers.DISABLED_Timing), 256x256:
// 0.003 ms for 3 segments, 0.26 ms for a tiled room's 60, 12 ms for uniform noise's 620 (the pairs are quadratic).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "foldvr/core/features/feature_layers.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Segments may be extended this far beyond their end points to meet: Hough end points stop up to a gap short of
// the true corner, and the corner pixels themselves are often missing from E where two edges meet.
constexpr double kSegmentExtensionPixels = 3.0;
// Below this image angle two segments are treated as parallel: one pixel of end-point error moves their
// intersection by 1/sin(angle) px, over 11 px at 5 degrees, more than the disc marking it.
constexpr double kMinImageAngleDegrees = 5.0;
// Depth is sampled along each segment from kIntersectionGapPixels to kSampleWindowPixels from the intersection,
// one sample a pixel: the gap skips the pixels the other line passes through, the window keeps the 3D direction
// local to the corner (a segment need not be straight in 3D further away, e.g. across a crease).
constexpr double kIntersectionGapPixels = 2.0;
constexpr double kSampleWindowPixels = 12.0;
constexpr int kMinRunSamples = 5;  // fewer consecutive samples give a direction dominated by pixel rounding
// Consecutive samples whose depths differ by more than this fraction are a discontinuity: smooth surfaces change
// less than that a pixel except within a few degrees of a vanishing point.
constexpr double kDepthJumpFraction = 0.1;
constexpr int kCornerRadiusPixels = 3;  // disc marked around a corner

bool hasGeometry(float depth) { return std::isfinite(depth) && depth > 0.0f; }

std::optional<glm::dvec2> intersectSegments(const ImageSegment& s, const ImageSegment& t, int width, int height) {
    const glm::dvec2 d1 = s.b - s.a, d2 = t.b - t.a;
    const double len1 = glm::length(d1), len2 = glm::length(d2);
    if (len1 < 1.0 || len2 < 1.0) return std::nullopt;
    const double cross = d1.x * d2.y - d1.y * d2.x;
    static const double minSine = std::sin(glm::radians(kMinImageAngleDegrees));
    if (std::abs(cross) < minSine * len1 * len2) return std::nullopt;
    const glm::dvec2 r = t.a - s.a;
    const double u = (r.x * d2.y - r.y * d2.x) / cross;  // along s, 0 at a, 1 at b
    const double v = (r.x * d1.y - r.y * d1.x) / cross;  // along t
    const double e1 = kSegmentExtensionPixels / len1, e2 = kSegmentExtensionPixels / len2;
    if (u < -e1 || u > 1 + e1 || v < -e2 || v > 1 + e2) return std::nullopt;
    const glm::dvec2 p = s.a + u * d1;
    if (p.x < -0.5 || p.y < -0.5 || p.x > width - 0.5 || p.y > height - 0.5) return std::nullopt;
    return p;
}

struct DepthSample {
    glm::ivec2 pixel;
    float depth;
};

// The nearest valid depth at `p` and at the pixels one step to either side of the segment (normal n).
std::optional<DepthSample> sampleAcross(glm::dvec2 p, glm::dvec2 n, const ImageFloat& depth) {
    std::optional<DepthSample> best;
    for (double side : {0.0, -1.0, 1.0}) {
        const glm::dvec2 q = p + side * n;
        const int x = int(std::lround(q.x)), y = int(std::lround(q.y));
        if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) continue;
        const float d = depth.at(x, y);
        if (hasGeometry(d) && (!best || d < best->depth)) best = DepthSample{{x, y}, d};
    }
    return best;
}

// 3D direction (view space) of segment s near its intersection x, or nothing if the depth there is unusable.
// Samples stay in a fixed array and only the longest continuous run is unprojected: this runs for every
// intersection, tens of thousands in a densely textured view.
std::optional<glm::dvec3> directionNear(const ImageSegment& s, glm::dvec2 x, const ImageFloat& depth,
                                        const glm::dmat4& inverseProjection) {
    constexpr int kMaxSamples = int(kSampleWindowPixels - kIntersectionGapPixels) + 1;  // per side
    const glm::dvec2 along = glm::normalize(s.b - s.a);
    const glm::dvec2 normal(-along.y, along.x);
    const double toA = glm::dot(s.a - x, along), toB = glm::dot(s.b - x, along);  // toA < toB
    std::array<DepthSample, kMaxSamples> samples;
    std::array<DepthSample, kMaxSamples> best;
    int bestSize = 0;
    for (double sign : {-1.0, 1.0}) {
        const double reach = std::min(kSampleWindowPixels, sign < 0 ? -toA : toB);  // on the segment only
        int size = 0;
        auto closeRun = [&] {
            if (size > bestSize) std::copy(samples.begin(), samples.begin() + size, best.begin()), bestSize = size;
            size = 0;
        };
        int taken = 0;
        for (double t = kIntersectionGapPixels; t <= reach && taken < kMaxSamples; t += 1.0, ++taken) {
            const std::optional<DepthSample> sample = sampleAcross(x + sign * t * along, normal, depth);
            if (!sample) {
                closeRun();
                continue;
            }
            if (size > 0) {
                const float previous = samples[size_t(size - 1)].depth;
                if (std::abs(sample->depth - previous) > kDepthJumpFraction * std::min(sample->depth, previous))
                    closeRun();
            }
            samples[size_t(size++)] = *sample;
        }
        closeRun();
    }
    if (bestSize < kMinRunSamples) return std::nullopt;
    // Mean of the far half minus mean of the near half: averages out the pixel rounding of single samples.
    const int half = bestSize / 2;
    glm::dvec3 first(0.0), second(0.0);
    auto point = [&](int i) {
        return unprojectPixel(glm::dvec2(best[size_t(i)].pixel), best[size_t(i)].depth, inverseProjection,
                              depth.width, depth.height);
    };
    for (int i = 0; i < half; ++i) first += point(i);
    for (int i = bestSize - half; i < bestSize; ++i) second += point(i);
    const glm::dvec3 direction = second - first;
    if (glm::length(direction) <= 0.0) return std::nullopt;
    return glm::normalize(direction);
}

}  // namespace

glm::dvec3 unprojectPixel(glm::dvec2 pixel, double linearDepth, const glm::dmat4& inverseProjection, int width,
                          int height) {
    const double ndcX = (pixel.x + 0.5) / width * 2.0 - 1.0;
    const double ndcY = 1.0 - (pixel.y + 0.5) / height * 2.0;
    // Two points of the pixel's ray (near plane and NDC z = 0, which stays finite with an infinite far plane);
    // the point of that line at -z = depth. A perspective ray passes through the eye, an orthographic one does not.
    const glm::dvec4 n = inverseProjection * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
    const glm::dvec4 m = inverseProjection * glm::dvec4(ndcX, ndcY, 0.0, 1.0);
    const glm::dvec3 p0 = glm::dvec3(n) / n.w, p1 = glm::dvec3(m) / m.w;
    const double t = (-linearDepth - p0.z) / (p1.z - p0.z);
    return p0 + t * (p1 - p0);
}

ImageFloat detectRightAngleCorners(const std::vector<ImageSegment>& segments, const ImageFloat& depth,
                                   const glm::dmat4& projection, const BakeParameters& parameters) {
    ImageFloat result(depth.width, depth.height, 0.0f);
    if (depth.width == 0 || depth.height == 0) return result;
    const glm::dmat4 inverseProjection = glm::inverse(projection);
    cv::Mat canvas(depth.height, depth.width, CV_32F, result.pixels.data());  // draws straight into result
    const double maxCosine = std::sin(glm::radians(parameters.cornerToleranceDegrees));  // |cos| of 90 +- tol
    for (size_t i = 0; i < segments.size(); ++i)
        for (size_t j = i + 1; j < segments.size(); ++j) {
            const std::optional<glm::dvec2> x = intersectSegments(segments[i], segments[j], depth.width, depth.height);
            if (!x) continue;
            // C is binary: an intersection inside a disc already marked cannot change it.
            const int cx = int(std::lround(x->x)), cy = int(std::lround(x->y));
            if (cx >= 0 && cy >= 0 && cx < depth.width && cy < depth.height && result.at(cx, cy) > 0.5f) continue;
            const std::optional<glm::dvec3> u = directionNear(segments[i], *x, depth, inverseProjection);
            if (!u) continue;
            const std::optional<glm::dvec3> v = directionNear(segments[j], *x, depth, inverseProjection);
            if (!v || std::abs(glm::dot(*u, *v)) > maxCosine) continue;
            cv::circle(canvas, cv::Point(cx, cy), kCornerRadiusPixels,
                       cv::Scalar(1.0), cv::FILLED, cv::LINE_8);
        }
    return result;
}

ViewLayers computeViewLayers(const ImageRGBA8& colour, const ImageFloat& depth, const glm::dmat4& projection,
                             const BakeParameters& parameters) {
    ViewLayers layers;
    layers.salience = ittiKochSalience(colour);
    layers.edges = detectEdges(colour, depth, parameters);
    layers.segments = detectLineSegments(layers.edges, parameters);
    layers.lines = drawSegments(layers.segments, colour.width, colour.height);
    layers.corners = detectRightAngleCorners(layers.segments, depth, projection, parameters);
    return layers;
}

}  // namespace foldvr
