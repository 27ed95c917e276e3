#include "foldvr/redirection_inputs.h"

#include "foldvr/derived_results.h"
#include "foldvr/errors.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/project.h"

namespace foldvr {

RedirectionInputs loadRedirectionInputs(const Project& project, Context& context) {
    const DerivedResults results(project);
    if (results.status(Stage::Bake) != ResultStatus::Fresh)
        throw InputError(results.pathOf("feature_map.bin"),
                         std::string(toString(results.status(Stage::Bake))) + " feature map: run foldvr bake " + project.file);
    if (results.status(Stage::Fold) != ResultStatus::Fresh)
        throw InputError(results.pathOf("fold.json"), std::string(toString(results.status(Stage::Fold))) + " folding: run foldvr fold " + project.file);
    RedirectionInputs in;
    in.scene = loadGltf(project.scenePath(), context);
    in.navmesh = std::make_unique<NavMesh>(NavMesh::load(project.navmeshPath()));
    in.folding = loadFolding(results.folder(), *in.navmesh);
    in.map = std::make_unique<BezierMap>(in.navmesh->quadMesh(), in.folding.vertices, in.folding.masses);
    AtlasOptions atlasOptions;
    atlasOptions.texelsPerMetre = project.bake.atlasTexelsPerMetre;
    in.atlas = buildAtlas(in.scene, atlasOptions, context);
    in.featureMap = loadFeatureMap(results.pathOf("feature_map.bin"));
    if (!matchesAtlas(in.featureMap, in.atlas))
        throw InputError(results.pathOf("feature_map.bin"), "does not match the scene's atlas: run foldvr bake --force " + project.file);
    return in;
}

}  // namespace foldvr
