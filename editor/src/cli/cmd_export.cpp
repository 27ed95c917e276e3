// foldvr export PROJECT --out PKG [--update]: the project's redirection package for the runtime library.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "foldvr/derived_results.h"
#include "foldvr/package_export.h"
#include "foldvr/project.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr export PROJECT --out PKG [--update]\n"
    "  Writes the redirection package PKG (docs/formats.md \"Package\"): the manifest, M and M', the feature buffer,\n"
    "  the baked atlas layer f and the scene's atlas coordinates and home quads, for the runtime library and\n"
    "  `foldvr play`. Refuses a project whose bake or folding is missing or stale, unless --update, which runs\n"
    "  `foldvr bake` and `foldvr fold` first where needed. PKG is written atomically.\n";

// Runs another subcommand in this process, as `foldvr NAME PROJECT` would.
int runStage(int (*run)(int, char**), const char* name, const std::string& project) {
    std::string command = std::string("foldvr ") + name, path = project;
    std::vector<char*> argv{command.data(), path.data(), nullptr};
    return run(2, argv.data());
}

}  // namespace

int runExport(int argc, char** argv) {
    Arguments args(argc, argv, 1, {{"help", false}, {"out", true}, {"update", false}});
    if (args.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("export needs exactly one PROJECT");
    const std::string out = args.required("out");
    const std::string projectPath = args.positional()[0];
    if (args.flag("update")) {
        const Project project = loadProject(projectPath);
        const DerivedResults results(project);
        if (results.status(Stage::Bake) != ResultStatus::Fresh && runStage(runBake, "bake", projectPath) != 0) return 1;
        if (results.status(Stage::Fold) != ResultStatus::Fresh && runStage(runFold, "fold", projectPath) != 0) return 1;
    }
    const Project project = loadProject(projectPath);
    StageConsole context;
    const size_t bytes = exportPackage(project, out, context);
    context.done();
    std::printf("exported %s (%.1f MB)\n", out.c_str(), double(bytes) / 1e6);
    return 0;
}

}  // namespace foldvr::cli
