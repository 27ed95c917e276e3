#pragma once
// A project's baked feature map with the atlas it was baked on: the one place that builds a project's atlas,
// loads PROJECT.d/feature_map.bin and checks the two belong together, with one wording for each problem. The
// fold, evaluate, bench, layer views and Step 3's inputs all start from here.
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/core/scene/atlas.h"

namespace foldvr {

class Context;
struct Project;
struct Scene;

// The atlas of `scene` at the project's density (deterministic: the layout the bake used for the same scene).
Atlas projectAtlas(const Project& project, const Scene& scene, Context& context);

struct BakedMap {
    Atlas atlas;
    FeatureMapFile file;
    bool stale = false;  // an input changed since the bake (only with Freshness::StaleAllowed)
};
enum class Freshness { Required, StaleAllowed };

// The check loadBakedMap starts with, for callers that want it before loading anything: InputError when the map is
// missing or stale, with the messages below.
void requireFreshBake(const Project& project);

// Throws InputError naming feature_map.bin and the command that fixes it when the map is missing ("run foldvr bake
// PROJECT"), stale unless allowed (the same), unreadable, or made for another atlas ("run foldvr bake --force PROJECT").
BakedMap loadBakedMap(const Project& project, const Scene& scene, Context& context, Freshness freshness = Freshness::Required);

// The baked level as a whole: the project's geometry (project_geometry.h) and its fresh bake on it. Checks the bake's
// freshness before loading anything (requireFreshBake), then loads as loadProjectGeometry and loadBakedMap do.
struct BakedProject {
    ProjectGeometry geometry;
    BakedMap baked;
};
BakedProject loadBakedProject(const Project& project, Context& context, SceneTextures textures);

}  // namespace foldvr
