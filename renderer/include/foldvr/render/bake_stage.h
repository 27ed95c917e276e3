#pragma once
// Step 1 for a project as a whole: load the scene and M, bake the feature map on an offscreen GL context of the
// calling thread, and save it atomically with its stamp. `foldvr bake` and the editor's background bake both run
// this, so they write the same file. It reports progress "bake" per viewpoint and polls the context's cancel
// between viewpoints: a cancelled bake throws Cancelled and leaves the previous map as it was. Unless `force`, it
// starts from the terms the last bake kept (PROJECT.d/feature_terms.bin, feature_terms.h) where they were made from
// the same scene and layer settings: a change of the weights or the blur then only recombines f (no rendering),
// and a mesh edit that only added viewpoints bakes those. `force` bakes every viewpoint.
#include <string>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"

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

// Creates its own headless context (EGL), so it may run on a worker thread beside a window's context.
BakeStageResult bakeProject(const Project& project, bool force, Context& context);

}  // namespace foldvr
