#pragma once
// What Step 3 reads of a project, loaded once and checked fresh: the scene, M, the stored folding M' with its Bezier
// map, the atlas and the baked feature map. `foldvr walk`, `foldvr export` and the tests start from here.
#include <memory>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/folding.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"

namespace foldvr {

class Context;
struct Project;

struct RedirectionInputs {
    Scene scene;
    std::unique_ptr<NavMesh> navmesh;
    Folding folding;
    std::unique_ptr<BezierMap> map;
    Atlas atlas;
    FeatureMapFile featureMap;
};

// Throws InputError when the bake or the folding is missing or stale (naming the command that brings it up to
// date), when the feature map does not match the scene's atlas, or when an input is unreadable.
RedirectionInputs loadRedirectionInputs(const Project& project, Context& context);

}  // namespace foldvr
