// foldvr: the editor by default, headless subcommands for batch work (docs/cli.md).
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "foldvr/runtime/errors.h"

namespace {

const char* kUsage =
    "usage: foldvr [PROJECT]                 open the editor\n"
    "       foldvr info FILE                  statistics and validation of a scene, navigation mesh or project\n"
    "       foldvr navmesh SCENE --out F.obj [--cell M] [--clearance M] [--max-slope DEG] [--floor Y]\n"
    "       foldvr new PROJECT --scene S --navmesh N [--space WxD] [--force]\n"
    "       foldvr render PROJECT [--eye x,y,z --yaw D --pitch D | --top] --size WxH --out F.png [--depth F.png]\n"
    "                             [--layer f|g [--range LO,HI]]\n"
    "       foldvr bake PROJECT [--force] [--dump-views DIR [--views I,J]]\n"
    "       foldvr fold PROJECT [--method mass-spring|isometric] [--no-feature-guidance] [--animate DIR]\n"
    "       foldvr walk PROJECT --out DIR [--frames N] [--size WxH]\n"
    "       foldvr simulate PROJECT --method s2c [--out DIR]\n"
    "       foldvr export PROJECT --out PKG [--update]\n"
    "       foldvr play PKG --scene SCENE --out DIR [--frames N] [--size WxH]\n"
    "       foldvr evaluate PROJECT... --out DIR [--frames N] [--size WxH] [--no-report]\n"
    "       foldvr render PROJECT --redirected --physical x,z,yaw --out F.png [--no-refinement]\n"
    "       foldvr bench bake|fold|render PROJECT [--viewpoints N | --frames N]\n"
    "Run 'foldvr COMMAND --help' for the options of a command.\n";

struct Command {
    const char* name;
    int (*run)(int, char**);
};
const Command kCommands[] = {
    {"info", foldvr::cli::runInfo},
    {"new", foldvr::cli::runNew},
    {"render", foldvr::cli::runRender},
    {"bake", foldvr::cli::runBake},
    {"bench", foldvr::cli::runBench},
    {"fold", foldvr::cli::runFold},
    {"walk", foldvr::cli::runWalk},
    {"simulate", foldvr::cli::runSimulate},
    {"navmesh", foldvr::cli::runNavMesh},
    {"evaluate", foldvr::cli::runEvaluate},
    {"export", foldvr::cli::runExport},
    {"play", foldvr::cli::runPlay},
    {"editor", foldvr::cli::runEditor},
};

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    int (*run)(int, char**) = foldvr::cli::runEditor;
    int shift = 1;
    if (argc >= 2 && argv[1][0] != '-') {
        for (const Command& c : kCommands)
            if (std::strcmp(argv[1], c.name) == 0) {
                run = c.run;
                shift = 2;
            }
        // Anything else is a project to open in the editor.
    }
    try {
        // Subcommands see argv[0] = "foldvr COMMAND" and their own arguments from index 1.
        return run(argc - shift + 1, argv + shift - 1);
    } catch (const foldvr::cli::UsageError& e) {
        std::fflush(stdout);  // what was printed before the error comes first, also through a pipe
        std::fprintf(stderr, "foldvr: %s\n%s", e.what(), kUsage);
        return 2;
    } catch (const foldvr::Cancelled&) {
        std::fflush(stdout);
        std::fprintf(stderr, "foldvr: cancelled\n");
        return 130;
    } catch (const std::exception& e) {
        std::fflush(stdout);
        std::fprintf(stderr, "foldvr: error: %s\n", e.what());
        return 1;
    }
}
