// A project's feature map with its atlas (baked_map.h).
#include "foldvr/core/project/baked_map.h"

#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

Atlas projectAtlas(const Project& project, const Scene& scene, Context& context) {
    AtlasOptions options;
    options.texelsPerMetre = project.bake.atlasTexelsPerMetre;
    return buildAtlas(scene, options, context);
}

namespace {

// Missing always throws; stale throws unless allowed, and says so.
bool checkBake(const Project& project, const std::string& path, Freshness freshness) {
    switch (DerivedResults(project).status(Stage::Bake)) {
        case ResultStatus::Missing: throw InputError(path, "no feature map: run foldvr bake " + project.file);
        case ResultStatus::Stale:
            if (freshness == Freshness::Required)
                throw InputError(path, "the feature map is stale (an input changed since the bake): run foldvr bake " + project.file);
            return true;
        case ResultStatus::Fresh: break;
    }
    return false;
}

}  // namespace

void requireFreshBake(const Project& project) { checkBake(project, DerivedResults(project).pathOf("feature_map.bin"), Freshness::Required); }

BakedMap loadBakedMap(const Project& project, const Scene& scene, Context& context, Freshness freshness) {
    const DerivedResults results(project);
    const std::string path = results.pathOf("feature_map.bin");
    BakedMap out;
    out.stale = checkBake(project, path, freshness);
    out.file = loadFeatureMap(path);
    out.atlas = projectAtlas(project, scene, context);
    if (!matchesAtlas(out.file, out.atlas))
        throw InputError(path, "the feature map does not match the scene's atlas: run foldvr bake --force " + project.file);
    return out;
}

BakedProject loadBakedProject(const Project& project, Context& context, SceneTextures textures) {
    requireFreshBake(project);  // before the scene is loaded
    ProjectGeometry geometry = loadProjectGeometry(project, context, textures);
    BakedMap baked = loadBakedMap(project, geometry.scene, context);
    return BakedProject{std::move(geometry), std::move(baked)};
}

}  // namespace foldvr
