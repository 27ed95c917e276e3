// foldvr navmesh SCENE --out F.obj: a navigation mesh generated from the scene's walkable floor.
#include <algorithm>
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/physical_space.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr navmesh SCENE --out F.obj [--cell M] [--eye-height M] [--clearance M] [--max-slope DEG]\n"
    "                      [--step M] [--floor Y] [--paths [--width M] [--grid] [--room M]]\n"
    "  Generates a quad navigation mesh over the scene's walkable floor: a grid of --cell metre quads (default 1)\n"
    "  kept where an upward-facing surface no steeper than --max-slope (default 30) lies within --step (default\n"
    "  0.25 m) of the floor height with --clearance (default 2 m, at least --eye-height, default 1.6) of head room,\n"
    "  the largest connected piece. The floor height is --floor, or the level where most cells stand under a\n"
    "  ceiling. The result is validated like any navigation mesh and written atomically.\n"
    "  --paths generates a path network instead: the skeleton of the walkable floor (sampled at a third of the\n"
    "  cell), pruned of spurs shorter than --width (default 1.5 m), as strips two quads across that follow the\n"
    "  paths, --cell metres long (default and most: half the width), with a fan of quads at each junction; where\n"
    "  such strips cannot be built, or with --grid, grid quads of --cell metres within half the width of the\n"
    "  skeleton (a staircase where a path runs diagonally); the output says which. Whole floors cannot be folded\n"
    "  into a small room without shrinking every step; paths can (docs/method.md \"Path networks\"). Quads are\n"
    "  then split in four until a quarter turn at the tightest radius a room of shorter side --room metres\n"
    "  (default 4, the default physical space; 0: no split) leaves the paths spans four of them, so that the\n"
    "  folding bends a path over several quads instead of kinking it at one.\n";

class NavMeshConsole : public ConsoleContext {
public:
    void progress(const std::string&, size_t done, size_t total) override {
        bar_.update(done, total);
        if (InterruptGuard::interrupted()) requestCancel();
    }
    void done() { bar_.finish(); }

private:
    ProgressBar bar_{"rows"};
};

}  // namespace

int runNavMesh(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "navmesh", "SCENE", {{"out", true}, {"cell", true}, {"eye-height", true},
                        {"clearance", true}, {"max-slope", true}, {"step", true}, {"floor", true},
                        {"paths", false}, {"width", true}, {"grid", false}, {"room", true}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string scenePath = args.positional()[0], out = args.required("out");
    NavMeshGenerationParameters p;
    p.cellSize = args.number("cell").value_or(p.cellSize);
    p.eyeHeight = args.number("eye-height").value_or(p.eyeHeight);
    p.headClearance = args.number("clearance").value_or(p.headClearance);
    p.maxSlopeDegrees = args.number("max-slope").value_or(p.maxSlopeDegrees);
    p.stepTolerance = args.number("step").value_or(p.stepTolerance);
    p.floorHeight = args.number("floor").value_or(p.floorHeight);
    const bool paths = args.flag("paths");
    PathNetworkParameters pathParameters;
    pathParameters.width = args.number("width").value_or(pathParameters.width);
    if (!paths && args.value("width")) throw UsageError("--width is for --paths");
    if (!paths && args.flag("grid")) throw UsageError("--grid is for --paths");
    pathParameters.followPaths = !args.flag("grid");
    if (!paths && args.value("room")) throw UsageError("--room is for --paths");
    pathParameters.roomShorterSide = args.number("room").value_or(std::min(PhysicalSpace{}.width, PhysicalSpace{}.depth));
    if (paths) p.cellSize = args.number("cell").value_or(0.5 * pathParameters.width);
    NavMeshConsole context;
    GltfLoadOptions geometryOnly;
    geometryOnly.loadImages = false;
    const Scene scene = loadGltf(scenePath, context, geometryOnly);
    InterruptGuard interrupt;
    if (paths) {
        const GeneratedPathNetwork network = generatePathNetwork(scene, p, pathParameters, scenePath, context);
        context.done();
        const NavMesh mesh = NavMesh::fromRaw(network.navmesh.mesh, out);
        mesh.save(out);
        std::printf("floor at y = %.3f m, %.1f m^2 of it under quads of %.2f m; skeleton %.1f m after pruning %zu spurs "
                    "shorter than %.2f m; paths %.2f m wide: %zu quads, %.1f m^2; wrote %s\n",
                    network.navmesh.floorHeight, network.floorArea, p.cellSize, network.skeletonLength,
                    network.spursPruned, pathParameters.width, pathParameters.width, network.navmesh.keptCells, mesh.walkableArea(), out.c_str());
        std::printf("%s\n", describePathQuads(network).c_str());
        return 0;
    }
    const GeneratedNavMesh generated = generateNavMesh(scene, p, scenePath, context);
    context.done();
    const NavMesh mesh = NavMesh::fromRaw(generated.mesh, out);
    mesh.save(out);
    std::printf("floor at y = %.3f m; %zu walkable cells, kept the largest piece: %zu quads of %.2f m, %.1f m^2; wrote %s\n",
                generated.floorHeight, generated.walkableCells, generated.keptCells, p.cellSize, mesh.walkableArea(),
                out.c_str());
    return 0;
}

}  // namespace foldvr::cli
