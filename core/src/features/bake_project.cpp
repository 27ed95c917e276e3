// The whole-project bake (bake_project.h).
#include "foldvr/core/features/bake_project.h"
#include "foldvr/core/project/project_geometry.h"

#include <chrono>
#include <filesystem>
#include <optional>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/features/feature_terms.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

std::string describeBake(const BakeStageResult& r) {
    if (!r.resumed) return "baked " + std::to_string(r.viewpointsBaked) + " viewpoints";
    if (r.viewpointsBaked == 0) return "combined f from the kept terms (no viewpoint rendered)";
    return "baked " + std::to_string(r.viewpointsBaked) + " of " + std::to_string(r.viewpoints) + " viewpoints (the others from the kept terms)";
}

BakeStageResult bakeProject(const Project& project, const BakeOptions& options, Context& context) {
    const bool force = options.force;
    const auto start = std::chrono::steady_clock::now();
    const DerivedResults results(project);
    BakeStageResult result;
    result.mapPath = results.pathOf("feature_map.bin");
    if (!force && results.status(Stage::Bake) == ResultStatus::Fresh) {
        result.skipped = true;
        return result;
    }
    const ProjectGeometry geometry = loadProjectGeometry(project, context);  // the views render textured
    const Scene& scene = geometry.scene;
    const NavMesh& navmesh = geometry.navmesh;
    context.throwIfCancelled();
    // The terms of the last bake, when they were made from this scene with these layer settings (feature_terms.h).
    const std::string termsPath = results.pathOf("feature_terms.bin"), layers = layerFingerprint(project);
    std::optional<FeatureTerms> earlier;
    std::error_code ec;
    if (!force && std::filesystem::exists(termsPath, ec)) {
        try {
            earlier = loadFeatureTerms(termsPath);
            if (earlier->layerFingerprint != layers) earlier.reset();
        } catch (const InputError& e) {
            context.warn(std::string(e.what()) + ": baking every viewpoint");
        }
    }
    FeatureBaker baker(scene, navmesh, project.bake, context, earlier ? &*earlier : nullptr);
    result.viewpoints = baker.viewpoints().size();
    result.viewpointsBaked = baker.viewpointsToBake();
    result.resumed = baker.resumed();
    if (!baker.finished()) {
        FOLDVR_CHECK(bool(options.viewSources), "a bake that renders needs a view source factory");
        const std::unique_ptr<ViewSource> source = options.viewSources(scene);
        while (!baker.finished()) {
            context.throwIfCancelled();  // between viewpoints: nothing written yet
            baker.step(*source);
            context.progress("bake", baker.viewpointsDone(), baker.viewpointsToBake());
        }
        baker.waitForPending();
    }  // the source (and the renderer's GL objects in it) goes here
    context.throwIfCancelled();
    const FeatureMap map = baker.finish();
    FeatureTerms terms = baker.terms();
    terms.layerFingerprint = layers;
    results.ensureFolder();
    saveFeatureMap(result.mapPath, baker.atlas(), map);
    saveFeatureTerms(termsPath, terms);
    result.termsPath = termsPath;
    result.termsMemoryBytes = terms.memoryBytes();
    results.markFresh(Stage::Bake);
    result.timings = baker.timings();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace foldvr
