// `foldvr fold` as one call (fold_stage.h: foldProject), shared by the subcommand and the editor's fold job.
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/baked_map.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

FoldStageResult foldProject(const Project& project, const FoldOptions& options, Context& context) {
    requireFreshBake(project);  // before the scene is loaded
    GltfLoadOptions geometryOnly;
    geometryOnly.loadImages = false;  // the sensitivity reads f from the atlas, not the textures
    const Scene scene = loadGltf(project.scenePath(), context, geometryOnly);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    const BakedMap baked = loadBakedMap(project, scene, context);
    const Atlas& atlas = baked.atlas;
    const FeatureMapFile& map = baked.file;
    const DerivedResults results(project);
    const FoldMethod method = options.method.value_or(projectFoldMethod(project.fold));
    FoldStageResult result = runFoldStage(project, scene, navmesh, atlas, map.map, options.featureGuidance, context, method);
    if (result.chosen().report.fitted) {
        results.ensureFolder();
        saveFoldResult(results.folder(), navmesh, result);
        results.markFresh(Stage::Fold);
    }
    return result;
}

}  // namespace foldvr
