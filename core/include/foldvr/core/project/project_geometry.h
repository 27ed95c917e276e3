#pragma once
// A project's inputs at the first level, the geometry every stage starts from: its scene and its navigation mesh as
// saved, loaded with the errors that name their files. The baked level is baked_map.h (the atlas and f), the folded
// level redirection_inputs.h (with M' and the map); each checks its own freshness.
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr {

class Context;
struct Project;

struct ProjectGeometry {
    Scene scene;
    NavMesh navmesh;
};

// `textures`: load the scene's images too (the frames and figures compare textured views); the bake, the fold and
// the benchmarks of geometry need none. Throws InputError naming the scene or the mesh file.
enum class SceneTextures { Load, Skip };
ProjectGeometry loadProjectGeometry(const Project& project, Context& context, SceneTextures textures = SceneTextures::Load);

}  // namespace foldvr
