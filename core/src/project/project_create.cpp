#include <algorithm>
#include <cmath>
#include <filesystem>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

Project createProject(const std::string& projectPath, const std::string& scenePath, const std::string& navmeshPath,
                      PhysicalSpace space, bool overwrite, Context& context) {
    std::error_code ec;
    if (!overwrite && std::filesystem::exists(projectPath, ec))
        throw InputError(projectPath, "already exists (pass --force to overwrite it)");
    GltfLoadOptions quick;
    quick.loadImages = false;  // validating geometry is enough here; images are checked when the scene is opened
    const Scene scene = loadGltf(scenePath, context, quick);
    if (scene.triangleCount() == 0) throw InputError(scenePath, "the scene has no triangles");
    const NavMesh navmesh = NavMesh::load(navmeshPath);
    glm::dvec2 lo, hi;
    navmesh.bounds(lo, hi);
    space.centre = (lo + hi) * 0.5;
    Project project = makeProject(projectPath, scenePath, navmeshPath, space);
    saveProject(project, projectPath);
    return project;
}

}  // namespace foldvr

namespace foldvr {

Project createProjectWithGeneratedNavMesh(const std::string& projectPath, const std::string& scenePath,
                                          PhysicalSpace space, bool overwrite, Context& context, double pathWidth) {
    std::error_code ec;
    if (!overwrite && std::filesystem::exists(projectPath, ec))
        throw InputError(projectPath, "already exists (pass --force to overwrite it)");
    const std::string navmeshPath = navmeshPathBeside(projectPath);
    if (!overwrite && std::filesystem::exists(navmeshPath, ec))
        throw InputError(navmeshPath, "already exists: pass it as the navigation mesh, or --force to replace it");
    GltfLoadOptions quick;
    quick.loadImages = false;
    const Scene scene = loadGltf(scenePath, context, quick);
    if (pathWidth > 0.0) {
        NavMeshGenerationParameters quads;
        quads.cellSize = 0.5 * pathWidth;  // two quads across a path, the most generatePathNetwork allows
        PathNetworkParameters paths;
        paths.width = pathWidth;
        paths.roomShorterSide = std::min(space.width, space.depth);
        const GeneratedPathNetwork network = generatePathNetwork(scene, quads, paths, scenePath, context);
        writeObj(navmeshPath, network.navmesh.mesh);
        context.info("generated a path network of " + std::to_string(network.navmesh.keptCells) + " quads (" +
                     std::to_string(int(std::lround(network.skeletonLength))) + " m of paths) into " + navmeshPath + "; " +
                     describePathQuads(network));
        Project project = createProject(projectPath, scenePath, navmeshPath, space, true, context);
        project.fold.keepWalkingLength = true;
        project.render.homesPerFrame = true;  // geometry metres off the paths (docs/method.md "Homes chosen per frame")
        saveProject(project, projectPath);
        return project;
    }
    const GeneratedNavMesh generated = generateNavMesh(scene, NavMeshGenerationParameters{}, scenePath, context);
    writeObj(navmeshPath, generated.mesh);
    context.info("generated " + std::to_string(generated.keptCells) + " quads from the walkable floor into " + navmeshPath);
    return createProject(projectPath, scenePath, navmeshPath, space, true, context);
}

}  // namespace foldvr
