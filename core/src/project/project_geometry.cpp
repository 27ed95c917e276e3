// A project's scene and navigation mesh (project_geometry.h).
#include "foldvr/core/project/project_geometry.h"

#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/gltf_loader.h"

namespace foldvr {

ProjectGeometry loadProjectGeometry(const Project& project, Context& context, SceneTextures textures) {
    GltfLoadOptions options;
    options.loadImages = textures == SceneTextures::Load;
    Scene scene = loadGltf(project.scenePath(), context, options);
    context.throwIfCancelled();
    return ProjectGeometry{std::move(scene), NavMesh::load(project.navmeshPath())};
}

}  // namespace foldvr
