// foldvr info FILE: statistics and validation of a scene (.gltf/.glb), a navigation mesh (.obj) or a project.
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/report_format.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/room_fit.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr info FILE\n"
    "  FILE is a glTF scene (.gltf, .glb), a navigation mesh (.obj) or a FoldVR project.\n"
    "  Prints statistics and the validation report; exits 1 when the file is invalid.\n";

std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

int infoScene(const std::string& path) {
    ConsoleContext context;
    const Scene scene = loadGltf(path, context);
    std::printf("scene: %s\n%s", path.c_str(), formatSceneStatistics(scene.statistics()).c_str());
    return 0;
}

int infoNavMesh(const std::string& path) {
    const RawPolygonMesh raw = readObj(path);
    const NavMeshReport report = validateNavMesh(raw);
    std::printf("navigation mesh: %s\n  vertices: %zu\n  faces: %zu\n", path.c_str(), raw.vertices.size(), raw.faces.size());
    if (!report.ok()) {
        std::printf("  validation: %zu problem(s)\n", report.issues.size());
        for (const NavMeshIssue& issue : report.issues) std::printf("    %s: %s\n", toString(issue.problem), issue.message.c_str());
        throw InputError(path, report.summary());
    }
    const NavMesh navmesh = NavMesh::fromRaw(raw, path);
    std::printf("%s", formatNavMeshStatistics(navmesh).c_str());
    return 0;
}

int infoProject(const std::string& path) {
    const Project project = loadProject(path);
    for (const std::string& note : project.migrationNotes) std::fprintf(stderr, "note: %s: %s\n", project.file.c_str(), note.c_str());
    std::printf("project: %s\n  scene: %s\n  navigation mesh: %s\n", project.file.c_str(), project.scene.c_str(), project.navmesh.c_str());
    std::printf("  physical space: %.3f x %.3f m, centre (%.3f, %.3f), rotation %.1f deg\n", project.space.width,
                project.space.depth, project.space.centre.x, project.space.centre.y, project.space.rotationDegrees);
    ConsoleContext context;
    // With the textures decoded, as `info SCENE` loads it: the textured fraction counts loaded textures only.
    const Scene scene = loadGltf(project.scenePath(), context);
    std::printf("scene: %s\n%s", project.scenePath().c_str(), formatSceneStatistics(scene.statistics()).c_str());
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());
    std::printf("navigation mesh: %s\n%s", project.navmeshPath().c_str(), formatNavMeshStatistics(navmesh).c_str());
    std::printf("room fit: %s\n", describeRoomFit(estimateRoomFit(navmesh, project.space, project.evaluation),
                                                  project.evaluation).c_str());
    std::printf("folding method: %s\n", toString(projectFoldMethod(project.fold)));
    std::printf("rendering: %s\n", project.render.rigidView ? "rigid view (the scene as it is from the tracked pose, turned by the folding)"
                                                               : "mapped into P (the paper's Step 3 with the draw radius and fog)");
    const DerivedResults results(project);
    std::printf("derived results: %s\n", results.folder().c_str());
    for (Stage s : {Stage::Bake, Stage::Fold, Stage::Walk, Stage::Evaluate})
        std::printf("  %-9s %s\n", stageName(s), toString(results.status(s)));
    return 0;
}

}  // namespace

int runInfo(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "info", "FILE", {}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    const std::string path = args.positional()[0];
    const std::string ext = lowerExtension(path);
    if (ext == ".gltf" || ext == ".glb") return infoScene(path);
    if (ext == ".obj") return infoNavMesh(path);
    return infoProject(path);
}

}  // namespace foldvr::cli
