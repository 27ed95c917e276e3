// Atlas step 2: rasterising one chart in its own texel frame, with dilation (atlas.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "atlas_internal.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr::atlas_detail {
namespace {

// Texels: a texel centre within this distance of a chart triangle snaps to it. Bilinear sampling at a point
// reads the four texel centres within 1 texel on each axis, i.e. within sqrt(2), so every sample inside a
// triangle finds texels of its chart.
constexpr double kDilationRadius = 1.41421356237309515;  // sqrt(2), rounded up in the last bit
constexpr double kDilationRadius2 = 2.0 + 1e-9;          // squared, plus round-off slack
// Texels of empty border around the chart's bounding box before cropping, so dilated texels have indices >= 0.
constexpr double kFramePad = 2.0;
// Barycentric round-off still counted as inside (centres on a shared edge must land inside one of the two).
constexpr double kInsideSlack = 1e-9;

// Nearest point of triangle (a, b, c) to p, as barycentrics (b1, b2) of b and c (Ericson, Real-Time Collision
// Detection, 5.1.5; orientation-independent).
glm::dvec2 closestBarycentric(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const glm::dvec2 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {0, 0};
    const glm::dvec2 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return {d1 / (d1 - d3), 0};
    const glm::dvec2 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return {0, d2 / (d2 - d6)};
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {1 - w, w};
    }
    const double denom = 1.0 / (va + vb + vc);
    return {vb * denom, vc * denom};
}

glm::dvec3 pointAt(const Scene& scene, std::int32_t t, const glm::dvec2& bary) {
    const glm::dvec3 a = scene.vertices[scene.indices[3 * size_t(t)]].position;
    const glm::dvec3 b = scene.vertices[scene.indices[3 * size_t(t) + 1]].position;
    const glm::dvec3 c = scene.vertices[scene.indices[3 * size_t(t) + 2]].position;
    return a * (1.0 - bary.x - bary.y) + b * bary.x + c * bary.y;
}

// The chart's triangles projected into one frame, and the per-texel "nearest triangle so far".
class ChartFrame {
public:
    ChartFrame(const Scene& scene, const std::vector<std::int32_t>& triangles, const glm::dvec3& normal, double scale)
        : scene_(scene), triangles_(triangles), texelMetres_(1.0 / scale) {
        glm::dvec3 u, v;
        planeBasis(normal, u, v);
        // Relative to one corner, so that large world coordinates do not cost precision.
        const glm::dvec3 origin = scene.vertices[scene.indices[3 * size_t(triangles[0])]].position;
        corners_.resize(3 * triangles.size());
        glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
        for (size_t k = 0; k < triangles.size(); ++k)
            for (int j = 0; j < 3; ++j) {
                const glm::dvec3 p = glm::dvec3(scene.vertices[scene.indices[3 * size_t(triangles[k]) + j]].position) - origin;
                const glm::dvec2 q(glm::dot(p, u) * scale, glm::dot(p, v) * scale);
                corners_[3 * k + j] = q;
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
            }
        for (glm::dvec2& q : corners_) q = q - lo + glm::dvec2(kFramePad);
        width_ = int(std::ceil(hi.x - lo.x + 2 * kFramePad));
        height_ = int(std::ceil(hi.y - lo.y + 2 * kFramePad));
        const size_t texels = size_t(width_) * size_t(height_);
        owner_.resize(texels);
        distance2_.resize(texels);
        barycentric_.resize(texels);
    }

    // Rasterises the triangles whose local index has keep[k] set; returns per local triangle how many texel
    // centres inside it it owns. Sets overlaps[k] for a triangle that covers a texel centre already inside an
    // earlier triangle lying elsewhere in 3D (the chart overlaps itself in its plane).
    std::vector<int> rasterise(const std::vector<char>& keep, std::vector<char>& overlaps) {
        std::fill(owner_.begin(), owner_.end(), -1);
        std::fill(distance2_.begin(), distance2_.end(), std::numeric_limits<float>::infinity());
        std::vector<int> insideOwned(triangles_.size(), 0);
        overlaps.assign(triangles_.size(), 0);
        for (size_t k = 0; k < triangles_.size(); ++k)
            if (keep[k]) rasteriseTriangle(std::int32_t(k), overlaps);
        for (size_t i = 0; i < owner_.size(); ++i)
            if (owner_[i] >= 0 && distance2_[i] == 0.0f) ++insideOwned[owner_[i]];
        return insideOwned;
    }

    // Crops to the non-empty texels and converts to scene triangle indices.
    ChartRaster crop(const std::vector<char>& keep) const {
        ChartRaster out;
        int x0 = width_, y0 = height_, x1 = -1, y1 = -1;
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x)
                if (owner_[size_t(y) * width_ + x] >= 0) {
                    x0 = std::min(x0, x), x1 = std::max(x1, x);
                    y0 = std::min(y0, y), y1 = std::max(y1, y);
                }
        if (x1 < 0) return out;
        out.width = x1 - x0 + 1;
        out.height = y1 - y0 + 1;
        out.triangle.assign(size_t(out.width) * out.height, -1);
        out.barycentric.assign(out.triangle.size(), glm::vec2(0.0f));
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x) {
                const size_t from = size_t(y + y0) * width_ + (x + x0), to = size_t(y) * out.width + x;
                if (owner_[from] < 0) continue;
                out.triangle[to] = triangles_[owner_[from]];
                out.barycentric[to] = barycentric_[from];
                if (distance2_[from] == 0.0f) ++out.covered;
            }
        for (size_t k = 0; k < triangles_.size(); ++k) {
            if (!keep[k]) continue;
            out.triangles.push_back(triangles_[k]);
            for (int j = 0; j < 3; ++j) out.cornerTexel.push_back(glm::vec2(corners_[3 * k + j] - glm::dvec2(x0, y0)));
        }
        return out;
    }

private:
    void rasteriseTriangle(std::int32_t k, std::vector<char>& overlaps) {
        const glm::dvec2 a = corners_[3 * k], b = corners_[3 * k + 1], c = corners_[3 * k + 2];
        const glm::dvec2 ab = b - a, ac = c - a;
        const double det = ab.x * ac.y - ac.x * ab.y;
        // No area in the plane (degenerate): it covers no texel centre and would divide by zero below.
        if (!(std::abs(det) > 0.0)) return;
        const glm::dvec2 lo = glm::min(a, glm::min(b, c)) - kDilationRadius, hi = glm::max(a, glm::max(b, c)) + kDilationRadius;
        // Texel x has its centre at x + 0.5.
        const int xs = std::max(0, int(std::ceil(lo.x - 0.5))), xe = std::min(width_ - 1, int(std::floor(hi.x - 0.5)));
        const int ys = std::max(0, int(std::ceil(lo.y - 0.5))), ye = std::min(height_ - 1, int(std::floor(hi.y - 0.5)));
        for (int y = ys; y <= ye; ++y)
            for (int x = xs; x <= xe; ++x) {
                const glm::dvec2 p(x + 0.5, y + 0.5), ap = p - a;
                glm::dvec2 bary((ap.x * ac.y - ac.x * ap.y) / det, (ab.x * ap.y - ap.x * ab.y) / det);
                double d2 = 0.0;
                if (bary.x >= -kInsideSlack && bary.y >= -kInsideSlack && bary.x + bary.y <= 1.0 + kInsideSlack) {
                    bary = glm::clamp(bary, 0.0, 1.0);
                    if (bary.x + bary.y > 1.0) bary /= bary.x + bary.y;
                } else {
                    bary = closestBarycentric(p, a, b, c);
                    const glm::dvec2 q = a + ab * bary.x + ac * bary.y;
                    d2 = glm::dot(p - q, p - q);
                    if (d2 > kDilationRadius2) continue;
                }
                const size_t i = size_t(y) * width_ + x;
                const float d2f = float(d2);
                if (d2f == 0.0f && distance2_[i] == 0.0f && owner_[i] >= 0) {
                    // Inside two triangles: normal along a shared edge; an overlap when they lie apart in 3D
                    // (more than a texel: layered panels, spirals).
                    const glm::dvec3 mine = pointAt(scene_, triangles_[k], bary);
                    const glm::dvec3 theirs = pointAt(scene_, triangles_[owner_[i]], glm::dvec2(barycentric_[i]));
                    if (glm::length(mine - theirs) > texelMetres_) overlaps[k] = 1;
                }
                // Strictly nearer wins: on ties the lower triangle index (rasterised first) keeps the texel.
                if (d2f < distance2_[i]) {
                    distance2_[i] = d2f;
                    owner_[i] = k;
                    barycentric_[i] = glm::vec2(bary);
                }
            }
    }

    const Scene& scene_;
    const std::vector<std::int32_t>& triangles_;
    double texelMetres_;
    std::vector<glm::dvec2> corners_;  // 3 per triangle, texel units in the padded frame
    int width_ = 0, height_ = 0;
    std::vector<std::int32_t> owner_;  // local triangle index, -1 = none
    std::vector<float> distance2_;     // squared texel distance to the owner, 0 = inside
    std::vector<glm::vec2> barycentric_;
};

}  // namespace

glm::dvec2 projectedExtent(const Scene& scene, const std::vector<std::int32_t>& triangles, const glm::dvec3& normal) {
    glm::dvec3 u, v;
    planeBasis(normal, u, v);
    glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::int32_t t : triangles)
        for (int j = 0; j < 3; ++j) {
            const glm::dvec3 p = scene.vertices[scene.indices[3 * size_t(t) + j]].position;
            const glm::dvec2 q(glm::dot(p, u), glm::dot(p, v));
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    return triangles.empty() ? glm::dvec2(0.0) : hi - lo;
}

ChartRaster rasteriseChart(const Scene& scene, const std::vector<std::int32_t>& triangles, const glm::dvec3& normal,
                           double texelsPerMetre, std::vector<std::int32_t>& orphans,
                           std::vector<std::int32_t>& overlapping) {
    if (triangles.empty()) return {};
    ChartFrame frame(scene, triangles, normal, texelsPerMetre);
    std::vector<char> keep(triangles.size(), 1), overlaps;
    std::vector<int> inside = frame.rasterise(keep, overlaps);
    bool removed = false;
    for (size_t k = 0; k < triangles.size(); ++k) {
        if (overlaps[k]) overlapping.push_back(triangles[k]);
        else if (inside[k] == 0) orphans.push_back(triangles[k]);
        else continue;
        keep[k] = 0;
        removed = true;
    }
    // Again without the removed triangles, so that no texel points at a triangle that leaves the chart. A kept
    // triangle keeps the texel centres it owned (it was the first triangle containing them), so it still owns
    // one; centres freed by an overlapping triangle go to a kept one at the same place in 3D.
    std::vector<char> unused;
    if (removed) frame.rasterise(keep, unused);
    return frame.crop(keep);
}

}  // namespace foldvr::atlas_detail
