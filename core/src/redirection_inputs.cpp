#include "foldvr/redirection_inputs.h"

#include "foldvr/baked_map.h"
#include "foldvr/derived_results.h"
#include "foldvr/errors.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/project.h"

namespace foldvr {

RedirectionInputs loadRedirectionInputs(const Project& project, Context& context) {
    requireFreshBake(project);  // before anything is loaded; a stale bake makes the folding stale too
    const DerivedResults results(project);
    if (results.status(Stage::Fold) != ResultStatus::Fresh)
        throw InputError(results.pathOf("fold.json"), std::string(toString(results.status(Stage::Fold))) + " folding: run foldvr fold " + project.file);
    RedirectionInputs in;
    in.scene = loadGltf(project.scenePath(), context);
    in.navmesh = std::make_unique<NavMesh>(NavMesh::load(project.navmeshPath()));
    in.folding = loadFolding(results.folder(), *in.navmesh);
    in.map = std::make_unique<BezierMap>(in.navmesh->quadMesh(), in.folding.vertices, in.folding.masses);
    BakedMap baked = loadBakedMap(project, in.scene, context);
    in.atlas = std::move(baked.atlas);
    in.featureMap = std::move(baked.file);
    return in;
}

}  // namespace foldvr
