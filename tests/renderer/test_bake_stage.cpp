// The whole-project bake (bake_project.h) as the editor runs it: on a BackgroundJob's worker thread, with its own
// headless context, and cancellable without touching the stored map.
#include <gtest/gtest.h>

#include "foldvr/core/authoring/background_job.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/render/headless_view_source.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

namespace foldvr {
namespace {

// A corridor of 1 m quads, 8 m long, on the sample warehouse's floor (y = -7.5), baked coarsely so it takes seconds.
Project smallProject(const std::filesystem::path& dir) {
    std::string obj;
    for (int i = 0; i <= 8; ++i)
        obj += "v 30 -7.5 " + std::to_string(4 + i) + "\nv 31 -7.5 " + std::to_string(4 + i) + "\n";
    for (int i = 0; i < 8; ++i)
        obj += "f " + std::to_string(2 * i + 1) + " " + std::to_string(2 * i + 3) + " " + std::to_string(2 * i + 4) + " " +
               std::to_string(2 * i + 2) + "\n";
    test::writeFile(dir / "corridor.obj", obj);
    RecordingContext quiet;
    Project project = createProject((dir / "corridor.foldvr").string(),
                                    test::sourcePath("projects/underworks_warehouse/scene.gltf").string(),
                                    (dir / "corridor.obj").string(), PhysicalSpace{}, false, quiet);
    project.bake.viewpointSpacing = 2.0;
    project.bake.viewResolution = 64;
    saveProject(project, project.file);
    return loadProject(project.file);
}

TEST(BakeStage, ABakeOnAWorkerThreadWritesAFreshMapAndSkipsWhenFresh) {
    const Project project = smallProject(test::scratchDir());
    BackgroundJob job("bake", [&](Context& context) { bakeProject(project, headlessBake(false), context); });
    job.wait();
    const BackgroundJob::Status status = job.status();
    ASSERT_EQ(status.state, BackgroundJob::State::Succeeded) << status.error;
    EXPECT_EQ(status.stage, "bake");
    EXPECT_GT(status.total, 0u);
    EXPECT_EQ(status.done, status.total);
    const DerivedResults results(project);
    EXPECT_EQ(results.status(Stage::Bake), ResultStatus::Fresh);
    RecordingContext quiet;
    EXPECT_TRUE(bakeProject(project, headlessBake(false), quiet).skipped);
    // Forced, on this thread: the same bytes (the bake is deterministic, whichever thread runs it).
    const std::string first = test::readFile(results.pathOf("feature_map.bin"));
    const BakeStageResult again = bakeProject(project, headlessBake(true), quiet);
    EXPECT_FALSE(again.skipped);
    EXPECT_GT(again.viewpoints, 0u);
    EXPECT_TRUE(test::readFile(results.pathOf("feature_map.bin")) == first);
}

TEST(BakeStage, ACancelledBakeLeavesThePreviousMapAsItWas) {
    const Project project = smallProject(test::scratchDir());
    RecordingContext quiet;
    bakeProject(project, headlessBake(false), quiet);
    const DerivedResults results(project);
    const std::string before = test::readFile(results.pathOf("feature_map.bin"));
    // Cancel at the first viewpoint's progress report: the bake must stop before writing anything.
    class CancelAtFirstProgress : public RecordingContext {
    public:
        void progress(const std::string&, size_t, size_t) override { requestCancel(); }
    } cancelling;
    EXPECT_THROW(bakeProject(project, headlessBake(true), cancelling), Cancelled);
    EXPECT_TRUE(test::readFile(results.pathOf("feature_map.bin")) == before);
    EXPECT_EQ(results.status(Stage::Bake), ResultStatus::Fresh);
}

}  // namespace
}  // namespace foldvr
