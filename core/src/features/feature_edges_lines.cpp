// Edges E (Canny on colour and on depth) and lines L (probabilistic Hough on E) of one view.
//
// Depth goes to 8 bit as disparity relative to the nearest surface, 255 * minDepth / depth, with "nothing drawn"
// (depth 0) at 0, i.e. infinitely far. Why 1/depth:
//  - scale-independent: scaling the whole scene (or the view's distances) leaves the image unchanged;
//  - a plane is affine in 1/depth across the image, so a slanted wall has a constant gradient and non-maximum
//    suppression finds no edge inside it; only depth discontinuities (and steep grazing ramps) have maxima;
//  - near steps, which are large on screen, get more of the 8 bits than far ones, as they do in binocular disparity.
// Background pixels lie at 0 = the limit of 1/depth, so the silhouette against the background is one step and
// produces one edge, with nothing beyond it.
//
// Measured (Release, fastest of 20 runs on the shared 2-core build machine, FeatureLayers.DISABLED_Timing), 256x256:
// edges 0.45 ms (plain room corner) to 1.0 ms (uniform noise); Hough with the extension 0.3 ms (3 segments),
// 3.9 ms (tiled room, 60 segments), 14 ms (uniform noise, 620 segments: the worst case).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "foldvr/core/features/feature_layers.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Hough accumulator resolution: one pixel in distance and one degree in angle, the finest a 1 px line drawing
// can distinguish at the view sizes of the bake (32-2048 px).
constexpr double kHoughRhoPixels = 1.0;
constexpr double kHoughThetaRadians = CV_PI / 180.0;
constexpr int kCannyAperture = 3;  // Sobel size the Canny thresholds in BakeParameters are meant for
// HoughLinesP's walker only follows pixels exactly on its rasterised line, and its line is quantised to the
// accumulator bins, so a segment stops where the edge drifts one pixel off it, often tens of pixels short of a
// corner. Each end is therefore extended while edge pixels lie within this distance across the segment. Where the
// walker kept the part within half a pixel of its line, a drift growing linearly along the line is within 1 px
// over twice that length, so each end grows by at most half the segment's length (which also stops segments from
// running on through dense texture, where some edge pixel is always within 1 px).
constexpr double kExtensionTolerancePixels = 1.0;
constexpr double kMaxExtensionFraction = 0.5;  // of the segment's length, per end

bool isEdge(const cv::Mat& binary, glm::dvec2 p) {
    const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
    return x >= 0 && y >= 0 && x < binary.cols && y < binary.rows && binary.at<std::uint8_t>(y, x) != 0;
}

// Moves `end` outward along `direction` while edge pixels near the line continue with gaps of at most maxGap px.
glm::dvec2 extendAlongEdges(const cv::Mat& binary, glm::dvec2 end, glm::dvec2 direction, double maxGap,
                            double maxLength) {
    const glm::dvec2 across(-direction.y, direction.x);
    glm::dvec2 last = end;
    double gap = 0.0;
    glm::dvec2 p = end + direction;
    for (double travelled = 1.0; travelled <= maxLength; travelled += 1.0, p += direction) {
        if (p.x < -0.5 || p.y < -0.5 || p.x > binary.cols - 0.5 || p.y > binary.rows - 0.5) break;
        bool supported = false;
        for (double offset : {0.0, -kExtensionTolerancePixels, kExtensionTolerancePixels})
            supported = supported || isEdge(binary, p + offset * across);
        if (supported) {
            last = p;
            gap = 0.0;
        } else if (++gap > maxGap) {
            break;
        }
    }
    return glm::dvec2(std::round(last.x), std::round(last.y));
}

bool hasGeometry(float depth) { return std::isfinite(depth) && depth > 0.0f; }

cv::Mat greyImage(const ImageRGBA8& colour) {
    cv::Mat rgba(colour.height, colour.width, CV_8UC4, const_cast<std::uint8_t*>(colour.pixels.data()));
    cv::Mat grey;
    cv::cvtColor(rgba, grey, cv::COLOR_RGBA2GRAY);
    return grey;
}

cv::Mat disparityImage(const ImageFloat& depth) {
    float nearest = 0.0f;
    for (float d : depth.pixels)
        if (hasGeometry(d) && (nearest == 0.0f || d < nearest)) nearest = d;
    cv::Mat out(depth.height, depth.width, CV_8U, cv::Scalar(0));
    if (nearest == 0.0f) return out;
    for (int y = 0; y < depth.height; ++y) {
        std::uint8_t* row = out.ptr<std::uint8_t>(y);
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            if (hasGeometry(d)) row[x] = cv::saturate_cast<std::uint8_t>(255.0f * nearest / d);
        }
    }
    return out;
}

}  // namespace

ImageFloat detectEdges(const ImageRGBA8& colour, const ImageFloat& depth, const BakeParameters& parameters) {
    FOLDVR_CHECK(colour.width == depth.width && colour.height == depth.height,
                 "colour and depth images of a view differ in size");
    ImageFloat result(colour.width, colour.height, 0.0f);
    if (colour.width == 0 || colour.height == 0) return result;
    cv::Mat colourEdges, depthEdges;
    cv::Canny(greyImage(colour), colourEdges, parameters.cannyLow, parameters.cannyHigh, kCannyAperture);
    cv::Canny(disparityImage(depth), depthEdges, parameters.depthCannyLow, parameters.depthCannyHigh, kCannyAperture);
    for (int y = 0; y < colour.height; ++y) {
        const std::uint8_t* a = colourEdges.ptr<std::uint8_t>(y);
        const std::uint8_t* b = depthEdges.ptr<std::uint8_t>(y);
        for (int x = 0; x < colour.width; ++x) result.at(x, y) = (a[x] | b[x]) ? 1.0f : 0.0f;
    }
    return result;
}

std::vector<ImageSegment> detectLineSegments(const ImageFloat& edges, const BakeParameters& parameters) {
    std::vector<ImageSegment> segments;
    if (edges.width == 0 || edges.height == 0) return segments;
    cv::Mat binary(edges.height, edges.width, CV_8U);
    for (int y = 0; y < edges.height; ++y) {
        std::uint8_t* row = binary.ptr<std::uint8_t>(y);
        for (int x = 0; x < edges.width; ++x) row[x] = edges.at(x, y) > 0.5f ? 255 : 0;
    }
    std::vector<cv::Vec4i> lines;
    cv::HoughLinesP(binary, lines, kHoughRhoPixels, kHoughThetaRadians,
                    std::max(1, int(std::lround(parameters.houghThreshold))), parameters.houghMinLineLength,
                    parameters.houghMaxLineGap);
    segments.reserve(lines.size());
    for (const cv::Vec4i& l : lines) {
        const glm::dvec2 a(l[0], l[1]), b(l[2], l[3]);
        if (a == b) continue;
        const glm::dvec2 direction = glm::normalize(b - a);
        const double maxExtension = kMaxExtensionFraction * glm::length(b - a);
        segments.push_back({extendAlongEdges(binary, a, -direction, parameters.houghMaxLineGap, maxExtension),
                            extendAlongEdges(binary, b, direction, parameters.houghMaxLineGap, maxExtension)});
    }
    return segments;
}

ImageFloat drawSegments(const std::vector<ImageSegment>& segments, int width, int height) {
    ImageFloat result(width, height, 0.0f);
    if (width == 0 || height == 0) return result;
    cv::Mat canvas(height, width, CV_32F, result.pixels.data());  // draws straight into result
    for (const ImageSegment& s : segments)
        cv::line(canvas, cv::Point(int(std::lround(s.a.x)), int(std::lround(s.a.y))),
                 cv::Point(int(std::lround(s.b.x)), int(std::lround(s.b.y))), cv::Scalar(1.0), 1, cv::LINE_8);
    return result;
}

}  // namespace foldvr
