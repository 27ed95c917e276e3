// The whole-project bake (bake_stage.h).
#include "foldvr/render/bake_stage.h"

#include <chrono>

#include "foldvr/derived_results.h"
#include "foldvr/feature_map_io.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/navmesh.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_view_source.h"

namespace foldvr {

BakeStageResult bakeProject(const Project& project, bool force, Context& context) {
    const auto start = std::chrono::steady_clock::now();
    const DerivedResults results(project);
    BakeStageResult result;
    result.mapPath = results.pathOf("feature_map.bin");
    if (!force && results.status(Stage::Bake) == ResultStatus::Fresh) {
        result.skipped = true;
        return result;
    }
    const Scene scene = loadGltf(project.scenePath(), context);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    context.throwIfCancelled();
    const auto gl = createHeadlessContext();
    {
        const SceneGpu gpu(scene);
        const SceneRenderer renderer;
        SceneViewSource source(gpu, renderer);
        FeatureBaker baker(scene, navmesh, project.bake, context);
        result.viewpoints = baker.viewpoints().size();
        while (!baker.finished()) {
            context.throwIfCancelled();  // between viewpoints: nothing written yet
            baker.step(source);
            context.progress("bake", baker.viewpointsDone(), baker.viewpoints().size());
        }
        context.throwIfCancelled();
        const FeatureMap map = baker.finish();
        results.ensureFolder();
        saveFeatureMap(result.mapPath, baker.atlas(), map);
        results.markFresh(Stage::Bake);
        result.timings = baker.timings();
    }  // GL objects go while their context is current
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace foldvr
