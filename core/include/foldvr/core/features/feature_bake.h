#pragma once
// Step 1, the bake (Alg. 1): every atlas texel is projected into the cube faces of every viewpoint; where it is
// visible (its depth matches the view's depth buffer within a relative epsilon) the view's layers give
// f_v = (w1 S + w2)(w3 E + w4 L + w5 C) + w6 g, and f = max(f, f_v). Then the chart-respecting blur. The maximum is
// kept as FeatureTerms (the largest S per combination of the binary layers, feature_terms.h), from which f is
// combined for any weights: the bake's f is that combination, so a weight change recombined equals a new bake.
// FeatureBaker is the stateful form (one viewpoint a step, for progress and cancellation); bakeFeatureMap the
// one-shot form.
#include <array>
#include <future>
#include <memory>
#include <vector>

#include "foldvr/core/features/feature_layers.h"
#include "foldvr/core/features/feature_terms.h"
#include "foldvr/core/project/parameters.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/view_source.h"

namespace foldvr {

class Context;
class NavMesh;
struct Scene;

// The baked atlas: one f and one g per atlas texel (0 on empty texels).
struct FeatureMap {
    std::vector<float> f;  // feature intensity, >= 0 (not clamped: weights may sum above 1)
    std::vector<float> g;  // geometric detail, [0, 1]
};

// Seconds spent in each stage, summed over views (and over threads for the per-face image stages).
struct BakeTimings {
    double atlas = 0, detail = 0, render = 0, salience = 0, edgesLinesCorners = 0, projection = 0, blur = 0;
};

// One cube face of one viewpoint, with its layers, for inspection (editor, --dump-views).
struct FaceInspection {
    RenderedView view;
    ViewTransform transform;
    ViewLayers layers;
    ImageFloat detail;    // g of the texels visible in this face, splatted at their pixels (0 elsewhere)
    ImageFloat combined;  // f_v of those texels
};

// f_v = (w1 S + w2)(w3 E + w4 L + w5 C) + w6 g per pixel of a view, from its layers and a per-pixel g image (e.g.
// the atlas's g rendered in the same view): the combined layer as the paper's Fig. 2 shows it.
ImageFloat combineViewLayers(const ViewLayers& layers, const ImageFloat& detail, const BakeParameters& parameters);

class FeatureBaker {
public:
    // Builds the atlas, geometric detail and viewpoints. The scene must outlive the baker. With `resumeFrom` (terms
    // of an earlier bake of the same scene and layer settings, layerFingerprint in derived_results.h), the baker
    // takes them over (moved from) when they match its atlas and hold no viewpoint it does not have, and bakes only
    // the viewpoints they lack (none: a weight change; a few: a mesh edit that added quads). Else it bakes all.
    FeatureBaker(const Scene& scene, const NavMesh& navmesh, const BakeParameters& parameters, Context& context,
                 FeatureTerms* resumeFrom = nullptr);
    ~FeatureBaker();

    const Atlas& atlas() const { return atlas_; }
    // g for every atlas texel (0 on empty texels), available from construction on.
    std::vector<float> detailLayer() const;
    const std::vector<glm::dvec3>& viewpoints() const { return viewpoints_; }  // all of them (inspect's indices)
    size_t viewpointsToBake() const { return toBake_.size(); }  // those step() renders: all, or those resumeFrom lacked
    size_t viewpointsDone() const { return done_; }             // of viewpointsToBake
    bool finished() const { return done_ == toBake_.size(); }
    bool resumed() const { return resumed_; }
    // The terms so far (after finish(): of every viewpoint), to keep beside the map.
    const FeatureTerms& terms() const { return terms_; }

    // Renders the next viewpoint's six faces through `source` (on the calling thread) and accumulates them into f
    // in the background; the next step, inspect() and finish() wait for it.
    void step(ViewSource& source);
    // The six faces of viewpoint `index` with all layers (does not change the bake).
    std::array<FaceInspection, 6> inspect(size_t index, ViewSource& source);
    // Combines f from the terms, blurs it within charts and returns the map; call once, after the last step.
    FeatureMap finish();
    // The map these terms give with these parameters' weights and blur (what finish() does with the baker's own).
    FeatureMap combine(const FeatureTerms& terms, const BakeParameters& parameters) const;
    const BakeTimings& timings() const { return timings_; }
    // Waits until the last step's background work is accumulated (rethrows its error).
    void waitForPending();

private:
    struct FaceResult;
    FaceResult processFace(const RenderedView& view, const ViewTransform& transform, ViewLayers* keepLayers,
                           BakeTimings& timings) const;
    void accumulate(size_t viewpoint, const std::array<FaceResult, 6>& faces, std::array<FaceInspection, 6>* inspection);

    const Scene& scene_;
    BakeParameters parameters_;
    Context& context_;
    Atlas atlas_;
    std::vector<glm::dvec3> viewpoints_;
    std::vector<size_t> texels_;            // indices of non-empty atlas texels
    std::vector<glm::vec3> texelPosition_;  // world position of each texel in texels_
    std::vector<float> texelDetail_;        // g of each texel in texels_
    FeatureTerms terms_;                    // per texel in texels_
    std::vector<size_t> toBake_;            // indices into viewpoints_ that step() renders, in order
    bool resumed_ = false;
    size_t done_ = 0;             // of toBake_ rendered (the last one may still be accumulating)
    std::future<void> pending_;   // the image stages and accumulation of the last rendered viewpoint
    BakeTimings timings_;
};

// The whole bake in one call, with progress ("bake", viewpoints done) and cancellation through `context`.
FeatureMap bakeFeatureMap(const Scene& scene, const NavMesh& navmesh, const BakeParameters& parameters,
                          ViewSource& source, Context& context, BakeTimings* timings = nullptr);

}  // namespace foldvr
