#include "foldvr/core/redirection/redirection_inputs.h"

#include <exception>
#include <thread>

#include "foldvr/core/project/baked_map.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

RedirectionInputs loadRedirectionInputs(const Project& project, Context& context) {
    requireFreshBake(project);  // before anything is loaded; a stale bake makes the folding stale too
    const DerivedResults results(project);
    if (results.status(Stage::Fold) != ResultStatus::Fresh)
        throw InputError(results.pathOf("fold.json"), std::string(toString(results.status(Stage::Fold))) + " folding: run foldvr fold " + project.file);
    RedirectionInputs in;
    // M, its folding (fold.json: megabytes of JSON) and the Bezier map on a second thread, beside the scene and its
    // atlas on this one: neither needs the other, and `context` stays with this thread.
    std::exception_ptr meshError;
    std::thread mesh([&] {
        try {
            in.navmesh = std::make_unique<NavMesh>(NavMesh::load(project.navmeshPath()));
            in.folding = loadFolding(results.folder(), *in.navmesh);
            in.map = std::make_unique<BezierMap>(in.navmesh->quadMesh(), in.folding.vertices, in.folding.masses);
        } catch (...) {
            meshError = std::current_exception();
        }
    });
    try {
        in.scene = loadGltf(project.scenePath(), context);
        BakedMap baked = loadBakedMap(project, in.scene, context);
        in.atlas = std::move(baked.atlas);
        in.featureMap = std::move(baked.file);
    } catch (...) {
        mesh.join();
        throw;
    }
    mesh.join();
    if (meshError) std::rethrow_exception(meshError);
    return in;
}

}  // namespace foldvr
