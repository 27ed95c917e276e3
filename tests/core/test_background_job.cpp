// Jobs on a worker thread: progress and log reach the UI side, cancel stops the work, errors are reported.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "foldvr/core/authoring/background_job.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

TEST(BackgroundJob, ReportsProgressAndLogAndSucceeds) {
    BackgroundJob job("count", [](Context& c) {
        for (size_t i = 1; i <= 5; ++i) c.progress("counting", i, 5);
        c.info("counted to 5");
    });
    job.wait();
    const BackgroundJob::Status s = job.status();
    EXPECT_EQ(s.state, BackgroundJob::State::Succeeded);
    EXPECT_EQ(s.stage, "counting");
    EXPECT_EQ(s.done, 5u);
    EXPECT_EQ(s.total, 5u);
    ASSERT_EQ(s.newLines.size(), 1u);
    EXPECT_EQ(s.newLines[0], "count: counted to 5");
    EXPECT_TRUE(job.status().newLines.empty());  // taken once
}

TEST(BackgroundJob, CancelStopsTheWorkAtItsNextCheck) {
    std::atomic<int> steps{0};
    BackgroundJob job("loop", [&](Context& c) {
        for (;;) {
            c.throwIfCancelled();
            ++steps;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    while (steps < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    job.cancel();
    job.wait();
    EXPECT_EQ(job.status().state, BackgroundJob::State::Cancelled);
    const int after = steps;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(steps, after);
}

TEST(BackgroundJob, AnErrorIsReportedNotThrown) {
    BackgroundJob job("bad", [](Context&) { throw InputError("scene.gltf", "truncated"); });
    job.wait();
    const BackgroundJob::Status s = job.status();
    EXPECT_EQ(s.state, BackgroundJob::State::Failed);
    EXPECT_EQ(s.error, "scene.gltf: truncated");
}

}  // namespace
}  // namespace foldvr
