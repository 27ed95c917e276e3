// A bake or a fold killed (SIGKILL) at any point leaves the previous result whole, loadable and marked stale, or
// the new one whole and marked fresh: never a half-written file or a fresh stamp on an old result (docs/robustness.md).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "cli/corridor_project.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"

namespace fs = std::filesystem;
using foldvr::test::corridorProject;
using foldvr::test::runFoldvr;

namespace foldvr {
namespace {

// Runs `foldvr COMMAND PROJECT` and kills it with SIGKILL after `delay` (or lets it finish first). True when the
// kill landed before the process ended.
bool runAndKill(const std::string& command, const std::string& project, std::chrono::milliseconds delay) {
    const pid_t pid = fork();
    if (pid == 0) {
        execl(FOLDVR_EXECUTABLE, FOLDVR_EXECUTABLE, command.c_str(), project.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    std::this_thread::sleep_for(delay);
    const bool killed = ::kill(pid, SIGKILL) == 0;
    int status = 0;
    waitpid(pid, &status, 0);
    return killed && WIFSIGNALED(status);
}

void editProject(const std::string& project, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = nlohmann::json::parse(test::readFile(project));
    edit(j);
    test::writeFile(project, j.dump(2));
}

TEST(CliInterrupted, AFoldKilledAnywhereLeavesAWholeResultMarkedForWhatItIs) {
    const fs::path dir = test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    ASSERT_EQ(runFoldvr("fold " + project).exitCode, 0);
    const std::string folder = project + ".d";
    const std::string previous = test::readFile(folder + "/fold.json");
    editProject(project, [](nlohmann::json& j) { j["fold"]["boundary_gain"] = j["fold"]["boundary_gain"].get<double>() + 1.0; });
    int killedMidway = 0;
    for (const int ms : {30, 120, 300, 600, 900, 1300, 1800, 2600, 4000}) {
        const bool killed = runAndKill("fold", project, std::chrono::milliseconds(ms));
        killedMidway += killed;
        const Project p = loadProject(project);
        const NavMesh navmesh = NavMesh::load(p.navmeshPath());
        ASSERT_NO_THROW(loadFolding(folder, navmesh)) << "killed after " << ms << " ms";
        const ResultStatus status = DerivedResults(p).status(Stage::Fold);
        const std::string now = test::readFile(folder + "/fold.json");
        if (status == ResultStatus::Fresh) {
            EXPECT_NE(now, previous) << "a fresh stamp on the previous result, killed after " << ms << " ms";
        } else {
            EXPECT_EQ(status, ResultStatus::Stale);
        }
        if (!killed) break;  // it finished: later kills would find nothing to interrupt
    }
    EXPECT_GT(killedMidway, 0) << "no kill landed while folding";
}

TEST(CliInterrupted, ABakeKilledAnywhereLeavesAWholeFeatureMapMarkedForWhatItIs) {
    const fs::path dir = test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    const std::string map = project + ".d/feature_map.bin";
    const std::string previous = test::readFile(map);
    editProject(project, [](nlohmann::json& j) { j["bake"]["salience_weight"] = j["bake"]["salience_weight"].get<double>() + 0.1; });
    int killedMidway = 0;
    for (const int ms : {30, 150, 400, 800, 1500, 2500, 4000}) {
        const bool killed = runAndKill("bake", project, std::chrono::milliseconds(ms));
        killedMidway += killed;
        ASSERT_NO_THROW(loadFeatureMap(map)) << "killed after " << ms << " ms";
        const ResultStatus status = DerivedResults(loadProject(project)).status(Stage::Bake);
        if (status == ResultStatus::Fresh)
            EXPECT_NE(test::readFile(map), previous) << "a fresh stamp on the previous map, killed after " << ms << " ms";
        else
            EXPECT_EQ(status, ResultStatus::Stale);
        if (!killed) break;
    }
    EXPECT_GT(killedMidway, 0) << "no kill landed while baking";
}

}  // namespace
}  // namespace foldvr
