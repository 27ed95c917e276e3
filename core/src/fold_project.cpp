// `foldvr fold` as one call (fold_stage.h: foldProject), shared by the subcommand and the editor's fold job.
#include "foldvr/atlas.h"
#include "foldvr/context.h"
#include "foldvr/derived_results.h"
#include "foldvr/errors.h"
#include "foldvr/feature_map_io.h"
#include "foldvr/fold_stage.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/navmesh.h"
#include "foldvr/project.h"

namespace foldvr {

FoldStageResult foldProject(const Project& project, bool featureGuidance, FoldMethod method, Context& context) {
    const DerivedResults results(project);
    const std::string mapPath = results.pathOf("feature_map.bin");
    switch (results.status(Stage::Bake)) {
        case ResultStatus::Missing: throw InputError(mapPath, "no feature map: run foldvr bake " + project.file + " first");
        case ResultStatus::Stale: throw InputError(mapPath, "the feature map is stale (an input changed): run foldvr bake " + project.file);
        case ResultStatus::Fresh: break;
    }
    GltfLoadOptions geometryOnly;
    geometryOnly.loadImages = false;  // the sensitivity reads f from the atlas, not the textures
    const Scene scene = loadGltf(project.scenePath(), context, geometryOnly);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    AtlasOptions atlasOptions;
    atlasOptions.texelsPerMetre = project.bake.atlasTexelsPerMetre;
    const Atlas atlas = buildAtlas(scene, atlasOptions, context);
    const FeatureMapFile map = loadFeatureMap(mapPath);
    if (!matchesAtlas(map, atlas)) throw InputError(mapPath, "the feature map does not match the scene's atlas: run foldvr bake --force");
    FoldStageResult result = runFoldStage(project, scene, navmesh, atlas, map.map, featureGuidance, context, method);
    if (result.chosen().report.fitted) {
        results.ensureFolder();
        saveFoldResult(results.folder(), navmesh, result);
        results.markFresh(Stage::Fold);
    }
    return result;
}

}  // namespace foldvr
