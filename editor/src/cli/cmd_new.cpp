// foldvr new PROJECT --scene S --navmesh N [--space WxD] [--force]
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/room_fit.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr new PROJECT --scene SCENE.gltf [--navmesh NAVMESH.obj] [--space WxD] [--force]\n"
    "  Creates a project with default parameters; the physical space (default 4x4 m) is centred on the\n"
    "  navigation mesh. Paths are stored relative to the project file. Without --navmesh, one is generated\n"
    "  from the scene's walkable floor (as foldvr navmesh does, default parameters) into\n"
    "  PROJECT_STEM.navmesh.obj beside the project. --force overwrites PROJECT (and that mesh).\n"
    "  --paths [--width M] generates a path network instead (foldvr navmesh --paths; default width 1.5 m,\n"
    "  quads of half the width) and sets fold.keep_walking_length, so the project folds isometrically.\n"
    "  Narrower paths keep more walking length in a small room (docs/evaluation.md \"How wide a path\").\n";

}  // namespace

int runNew(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "new", "PROJECT path", {{"scene", true}, {"navmesh", true}, {"space", true},
                        {"force", false}, {"paths", false}, {"width", true}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    PhysicalSpace space;
    if (auto s = args.value("space")) {
        try {
            space = parseSpaceSize(*s);
        } catch (const InputError& e) {
            throw UsageError("--space: " + e.problem());
        }
    }
    ConsoleContext context(true);  // what was generated, and how (the quads of a path network), is worth reading
    const auto navmesh = args.value("navmesh");
    const bool paths = args.flag("paths");
    if (navmesh && paths) throw UsageError("--paths generates the navigation mesh: leave out --navmesh");
    if (!paths && args.value("width")) throw UsageError("--width is for --paths");
    const double pathWidth = paths ? args.number("width").value_or(1.5) : 0.0;
    const Project project =
        navmesh ? createProject(args.positional()[0], args.required("scene"), *navmesh, space, args.flag("force"), context)
                : createProjectWithGeneratedNavMesh(args.positional()[0], args.required("scene"), space, args.flag("force"),
                                                    context, pathWidth);
    std::printf("created %s (scene %s, navigation mesh %s, physical space %.2f x %.2f m)\n", project.file.c_str(),
                project.scene.c_str(), project.navmesh.c_str(), project.space.width, project.space.depth);
    const NavMesh mesh = NavMesh::load(project.navmeshPath());
    std::printf("%s\nfolding method: %s\n", describeRoomFit(estimateRoomFit(mesh, project.space, project.evaluation), project.evaluation).c_str(),
                toString(projectFoldMethod(project.fold)));
    return 0;
}

}  // namespace foldvr::cli
