#pragma once
// View-dependent distortion delta_v (docs/pipeline.md "Metrics", the paper's Table 5 and Fig. 8): per triangle
// visible in the conventional frame (virtual camera, original scene), the 2D affine map from its projection there to
// its projection in the redirected frame (physical camera, mapped vertices of Step 3, with or without the
// refinement), scored with Sorkine's max(sigma_max, 1 / sigma_min); averaged over the visible triangles of a frame,
// then over the frames of a walkthrough.
//
// Triangles are the face copies the redirected frame draws (RedirectedScene: the scene tessellated to about a quad
// and copied per home region), those whose home quad lies within the geodesic radius (as RedirectedRenderer).
// Visibility without GL: the scene is ray cast (Embree, SceneRayCaster) into a depth cube map at the virtual eye; a
// copy is visible when its centroid lies inside the virtual camera's view and its depth along the cube face's axis
// is within depthTolerance (relative, and as many metres) of the cast's depth at its texel.
// Triangles behind either camera's near plane, or smaller than minProjectedArea in the conventional frame (edge-on or
// sub-pixel, whose map is ill-conditioned noise), are left out.
#include <memory>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/project/parameters.h"

namespace foldvr {

class NavMesh;
class SceneRayCaster;
struct Atlas;
struct RedirectedScene;
struct Scene;
struct WalkFrame;

// Sorkine's measure of the 2D triangle (a, b, c) mapped to (a2, b2, c2); infinity for a degenerate one.
double sorkineDistortion2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 a2, glm::dvec2 b2, glm::dvec2 c2);
// Its stretch sigma_max / sigma_min (distortion_metrics.h, stretchDistortion); infinity for a degenerate one.
double stretchDistortion2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 a2, glm::dvec2 b2, glm::dvec2 c2);

struct ViewDistortionOptions {
    int width = 320, height = 240;       // pixels of the reference frame the projections are measured in [8, 8192]
    int visibilityResolution = 128;      // cube face side of the visibility cast, texels [8, 2048]
    double minProjectedArea = 1.0;       // square pixels of the conventional projection below which a triangle is skipped
    double depthTolerance = 0.02;        // visibility depth test, relative and in metres [0, 1]
};

struct FrameViewDistortion {
    double refined = 0.0;  // average delta_v with the refinement
    double global = 0.0;   // average delta_v with the global Bezier map only
    // The medians over the same triangles: a few triangles seen nearly edge-on in the redirected frame score in the
    // thousands and dominate the averages, while the median says what most of the frame looks like.
    double refinedMedian = 0.0, globalMedian = 0.0;
    // The same triangles' stretch sigma_max / sigma_min, medians: the change of shape alone (Sorkine's measure mixes
    // in the change of size, and the refinement enlarges what the global map compressed).
    double refinedStretchMedian = 0.0, globalStretchMedian = 0.0;
    // The stretch medians over the triangles inside one refinement region: all three vertices see the same p_max
    // with a density > 0, so the refinement moves them by one map (Eq. 6, then the density blend). The other
    // triangles straddle a border between two p_max (or between refined and unrefined texels): their vertices
    // follow different maps, which shears them.
    double refinedStretchMedianOneRegion = 0.0, globalStretchMedianOneRegion = 0.0;
    size_t triangles = 0;           // triangle copies scored (finite in both)
    size_t oneRegionTriangles = 0;  // of which inside one refinement region
};

struct ViewDistortionSummary {
    double refinedAverage = 0.0, globalAverage = 0.0;  // mean over frames with at least one triangle
    double refinedMaximum = 0.0, globalMaximum = 0.0;  // of the per-frame averages
    double refinedMedian = 0.0, globalMedian = 0.0;    // mean over those frames of the per-frame medians
    // Stretch medians over every scored (frame, triangle) pair, pooled: a frame that sees a few triangles up close
    // would weigh as much as one that sees thousands in a mean of per-frame medians. All of them, and those inside
    // one refinement region, with the fraction of the scored pairs that are.
    double refinedStretchMedian = 0.0, globalStretchMedian = 0.0;
    double refinedStretchMedianOneRegion = 0.0, globalStretchMedianOneRegion = 0.0;
    double oneRegionFraction = 0.0;
    size_t frames = 0;                                // frames that counted
    std::vector<FrameViewDistortion> perFrame;
};

class ViewDistortionMeter {
public:
    // Everything referenced must outlive the meter. `eyeY`: floor height + eye height, both cameras. `atlasLayer`:
    // any layer with one float per atlas texel (e.g. FeatureMap::f); SceneRayCaster samples one, only depth is used.
    ViewDistortionMeter(const Scene& scene, const Atlas& atlas, const std::vector<float>& atlasLayer, const NavMesh& navmesh,
                        const RedirectedScene& redirected, const RenderParameters& parameters, double eyeY,
                        const ViewDistortionOptions& options = {});
    ~ViewDistortionMeter();
    FrameViewDistortion measure(const WalkFrame& frame) const;
    // The face copies (index = first vertex / 3 in RedirectedScene::vertices) seen from `frame`'s virtual pose.
    std::vector<int> visibleCopies(const WalkFrame& frame) const;
    ViewDistortionSummary measure(const std::vector<WalkFrame>& frames) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace foldvr
