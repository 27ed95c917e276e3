// `foldvr fold` as one call (fold_stage.h: foldProject), shared by the subcommand and the editor's fold job. It also
// keeps both runs where evaluate reads its rows of the project's method (keepFoldRunsForEvaluate): they are the same.
#include <exception>
#include <string>

#include "foldvr/core/evaluation/evaluate_project.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/baked_map.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

FoldStageResult foldProject(const Project& project, const FoldOptions& options, Context& context) {
    // The sensitivity reads f from the atlas, not the textures.
    const BakedProject in = loadBakedProject(project, context, SceneTextures::Skip);
    const Scene& scene = in.geometry.scene;
    const NavMesh& navmesh = in.geometry.navmesh;
    const Atlas& atlas = in.baked.atlas;
    const FeatureMapFile& map = in.baked.file;
    const DerivedResults results(project);
    const FoldMethod method = options.method.value_or(projectFoldMethod(project.fold));
    FoldStageResult result = runFoldStage(project, scene, navmesh, atlas, map.map, options.featureGuidance, context, method);
    if (result.chosen().report.fitted) {
        results.ensureFolder();
        saveFoldResult(results.folder(), navmesh, result);
        results.markFresh(Stage::Fold);
        try {
            keepFoldRunsForEvaluate(project, result);
        } catch (const std::exception& e) {
            // The folding is saved; evaluate folds again what it cannot read.
            context.warn(std::string("both runs not kept for evaluate: ") + e.what());
        }
    }
    return result;
}

}  // namespace foldvr
