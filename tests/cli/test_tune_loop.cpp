// The editor's live retune (tune_loop.h) driven as the editor drives it, on the small corridor project: a dragged
// slider gives one update, an undo restores without recomputing, and the results folder follows the project.
#include <gtest/gtest.h>

#include "cli/cli_support.h"
#include "corridor_project.h"
#include "foldvr/core/authoring/tune_loop.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"

namespace fs = std::filesystem;
using foldvr::test::runFoldvr;

namespace foldvr {

TEST(TuneLoop, ADraggedSliderGivesOneUpdateAnUndoRestoresWithoutRecomputingAndTheResultsFollow) {
    const fs::path dir = test::scratchDir();
    const std::string path = test::corridorProject(dir);
    ASSERT_EQ(runFoldvr("bake " + path).exitCode, 0);
    const Project original = loadProject(path);
    TuneLoop loop(original, /*settleSeconds=*/0.25);
    EXPECT_EQ(loop.state(), TuneLoop::State::Starting);
    ASSERT_TRUE(loop.settle()) << loop.message();
    EXPECT_EQ(loop.state(), TuneLoop::State::UpToDate);
    EXPECT_EQ(loop.updatesComputed(), 1u);
    EXPECT_EQ(DerivedResults(original).status(Stage::Fold), ResultStatus::Fresh);

    // A slider dragged over three values within the settle time: nothing starts while it moves.
    Project edited = original;
    for (const double t : {10.0, 10.05, 10.1}) {
        edited.bake.salienceWeight += 0.1;
        edited.fold.sensitivityExponent += 0.1;
        loop.request(edited, t);
        EXPECT_FALSE(loop.poll(t + 0.01));
        EXPECT_EQ(loop.state(), TuneLoop::State::Stale);
    }
    loop.poll(11.0);  // settled: one update starts
    ASSERT_TRUE(loop.settle()) << loop.message();
    EXPECT_EQ(loop.updatesComputed(), 2u);
    EXPECT_EQ(DerivedResults(edited).status(Stage::Bake), ResultStatus::Fresh);
    EXPECT_EQ(DerivedResults(edited).status(Stage::Fold), ResultStatus::Fresh);
    EXPECT_EQ(DerivedResults(original).status(Stage::Fold), ResultStatus::Stale);

    // Undo: the original is restored from the kept results, nothing solved.
    loop.request(original, 20.0);
    EXPECT_TRUE(loop.poll(21.0));
    EXPECT_EQ(loop.state(), TuneLoop::State::UpToDate);
    EXPECT_EQ(loop.updatesComputed(), 2u);
    EXPECT_EQ(loop.updatesRestored(), 1u);
    EXPECT_EQ(DerivedResults(original).status(Stage::Fold), ResultStatus::Fresh);

    // A layer setting is beyond the loop: it says so, and the results stay those shown.
    Project layers = original;
    layers.bake.cannyLow = 12.0;
    loop.request(layers, 30.0);
    loop.poll(31.0);
    EXPECT_FALSE(loop.settle());
    EXPECT_EQ(loop.state(), TuneLoop::State::Failed);
    EXPECT_NE(loop.message().find("bake again"), std::string::npos) << loop.message();
    EXPECT_EQ(DerivedResults(original).status(Stage::Fold), ResultStatus::Fresh);
}

}  // namespace foldvr
