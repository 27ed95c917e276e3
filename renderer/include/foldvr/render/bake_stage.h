#pragma once
// Step 1 for a project as a whole: load the scene and M, bake the feature map on an offscreen GL context of the
// calling thread, and save it atomically with its stamp. `foldvr bake` and the editor's background bake both run
// this, so they write the same file. It reports progress "bake" per viewpoint and polls the context's cancel
// between viewpoints: a cancelled bake throws Cancelled and leaves the previous map as it was.
#include <string>

#include "foldvr/context.h"
#include "foldvr/feature_bake.h"
#include "foldvr/project.h"

namespace foldvr {

struct BakeStageResult {
    std::string mapPath;     // PROJECT.d/feature_map.bin
    bool skipped = false;    // the stored map was fresh and force was false: nothing was done
    size_t viewpoints = 0;
    double seconds = 0.0;    // wall time of the bake (loading included)
    BakeTimings timings;
};

// Creates its own headless context (EGL), so it may run on a worker thread beside a window's context.
BakeStageResult bakeProject(const Project& project, bool force, Context& context);

}  // namespace foldvr
