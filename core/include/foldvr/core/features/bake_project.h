#pragma once
// Step 1 for a project as a whole: load the scene and M, bake the feature map through the view source the caller's
// factory makes (the renderer's headless GL source, renderer/headless_view_source.h, on the calling thread), and
// save it atomically with its stamp. `foldvr bake` and the editor's background bake both run
// this, so they write the same file. It reports progress "bake" per viewpoint and polls the context's cancel
// between viewpoints: a cancelled bake throws Cancelled and leaves the previous map as it was. Unless `force`, it
// starts from the terms the last bake kept (PROJECT.d/feature_terms.bin, feature_terms.h) where they were made from
// the same scene and layer settings: a change of the weights or the blur then only recombines f (no rendering),
// and a mesh edit that only added viewpoints bakes those. `force` bakes every viewpoint.
#include <functional>
#include <memory>
#include <string>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/view_source.h"

namespace foldvr {

struct BakeStageResult {
    std::string mapPath;     // PROJECT.d/feature_map.bin
    std::string termsPath;   // PROJECT.d/feature_terms.bin
    bool skipped = false;    // the stored map was fresh and force was false: nothing was done
    bool resumed = false;    // started from the kept terms
    size_t viewpoints = 0;   // of the mesh
    size_t viewpointsBaked = 0;  // rendered this time: all, or those the kept terms lacked
    size_t termsMemoryBytes = 0;
    double seconds = 0.0;    // wall time of the bake (loading included)
    BakeTimings timings;
};

// One line for the log: "baked N viewpoints", "baked K of N viewpoints (the others from the kept terms)" or
// "combined f from the kept terms (no viewpoint rendered)".
std::string describeBake(const BakeStageResult& result);

struct Scene;

struct BakeOptions {
    bool force = false;  // bake every viewpoint, even when the stored map is fresh or the kept terms would do
    // Makes the view source the viewpoints are rendered through, for `scene`, on the calling thread; called only
    // when a viewpoint must be rendered, and the source is dropped before the bake returns.
    std::function<std::unique_ptr<ViewSource>(const Scene& scene)> viewSources;
};

BakeStageResult bakeProject(const Project& project, const BakeOptions& options, Context& context);

}  // namespace foldvr
