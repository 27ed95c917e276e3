#pragma once
// View-dependent distortion delta_v (METHOD.md "Metrics", the paper's Table 5 and Fig. 8): per triangle visible in
// the conventional frame (virtual camera, original scene), the 2D affine map from its projection there to its
// projection in the redirected frame (physical camera, mapped vertices of Step 3, with or without the refinement),
// scored with Sorkine's max(sigma_max, 1 / sigma_min); averaged over the visible triangles of a frame, then over the
// frames of a walkthrough.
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

#include "foldvr/parameters.h"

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
    // The same triangles' stretch sigma_max / sigma_min, medians: the change of shape alone. Under a strong global
    // compression (translation gain ~0.3) Sorkine's measure is mostly the change of size, which the refinement does
    // not remove (it restores lengths around p_max while the camera distances stay compressed); what it removes is
    // the stretching (Fig. 8's statue), and this is where that shows.
    double refinedStretchMedian = 0.0, globalStretchMedian = 0.0;
    size_t triangles = 0;  // triangle copies scored (finite in both)
};

struct ViewDistortionSummary {
    double refinedAverage = 0.0, globalAverage = 0.0;  // mean over frames with at least one triangle
    double refinedMaximum = 0.0, globalMaximum = 0.0;  // of the per-frame averages
    double refinedMedian = 0.0, globalMedian = 0.0;    // mean over those frames of the per-frame medians
    double refinedStretchMedian = 0.0, globalStretchMedian = 0.0;  // mean over those frames of the per-frame medians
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
