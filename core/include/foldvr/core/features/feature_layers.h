#pragma once
// Step 1, "Per view" (docs/pipeline.md): the view-dependent feature layers of one rendered view - salience S, edges E,
// lines L and right-angle corners C - from its colour image CB and linear depth image ZB (metres, 0 = nothing drawn).
// Every layer has the view's size, rows top to bottom, values in [0, 1].
//
// Pixel coordinates: (0, 0) is the centre of the top-left pixel (OpenCV's convention), so pixel (x, y) has
// NDC x = (x + 0.5) / w * 2 - 1 and NDC y = 1 - (y + 0.5) / h * 2.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/core/project/parameters.h"
#include "foldvr/core/scene/image.h"

namespace foldvr {

struct ImageSegment {
    glm::dvec2 a{0.0}, b{0.0};  // end points, pixel coordinates
};

struct ViewLayers {
    ImageFloat salience;  // S in [0, 1]
    ImageFloat edges;     // E: 0 or 1
    ImageFloat lines;     // L: the segments drawn 1 px wide, 0 or 1
    ImageFloat corners;   // C: discs around right-angle intersections, 0 or 1
    std::vector<ImageSegment> segments;  // the line segments drawn into L
};

// Itti-Koch-Niebur (1998) salience of the colour image (alpha ignored), scaled so that its maximum is 1
// (all zero where nothing stands out, e.g. a uniform image). feature_salience.cpp.
ImageFloat ittiKochSalience(const ImageRGBA8& colour);

// Canny on the grey colour image or-ed with Canny on the depth image (as 1/depth, see feature_edges_lines.cpp).
// depth must have the colour's size. Values 0 or 1.
ImageFloat detectEdges(const ImageRGBA8& colour, const ImageFloat& depth, const BakeParameters& parameters);

// Probabilistic Hough transform on an edge layer (pixels > 0.5 are edges); each segment's ends are then extended
// along edge pixels within 1 px of it, which HoughLinesP's exact-pixel walker misses (feature_edges_lines.cpp).
std::vector<ImageSegment> detectLineSegments(const ImageFloat& edges, const BakeParameters& parameters);

// The segments drawn 1 px wide with value 1 into a width x height layer.
ImageFloat drawSegments(const std::vector<ImageSegment>& segments, int width, int height);

// View-space point (metres, OpenGL: camera looks along -z) seen at `pixel` of a width x height view whose linear
// depth (-z_view) there is `linearDepth`. Works for perspective and orthographic projections.
glm::dvec3 unprojectPixel(glm::dvec2 pixel, double linearDepth, const glm::dmat4& inverseProjection, int width,
                          int height);

// C: a disc around every intersection of two segments whose directions, unprojected with the depth image, are at
// 90 +- cornerToleranceDegrees in 3D. feature_corners.cpp.
ImageFloat detectRightAngleCorners(const std::vector<ImageSegment>& segments, const ImageFloat& depth,
                                   const glm::dmat4& projection, const BakeParameters& parameters);

// All four layers of one view. colour and depth must have the same size.
ViewLayers computeViewLayers(const ImageRGBA8& colour, const ImageFloat& depth, const glm::dmat4& projection,
                             const BakeParameters& parameters);

}  // namespace foldvr
