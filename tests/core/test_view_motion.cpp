// The rigid view's cost on walks with known answers: crab is the view's angle off the walking direction, view turn
// the view's turn beyond the head per physical metre.
#include <gtest/gtest.h>

#include <vector>

#include "foldvr/core/metrics/view_motion.h"

namespace foldvr {
namespace {

// A straight physical walk of `metres` along x at 4 cm a frame, head and virtual heading at yaw 0.
std::vector<WalkFrame> straightWalk(double metres) {
    std::vector<WalkFrame> frames;
    for (double x = 0.0; x <= metres + 1e-9; x += 0.04) {
        WalkFrame f;
        f.physicalPosition = f.virtualPosition = {x, 0.0};
        frames.push_back(f);
    }
    return frames;
}

TEST(ViewMotion, AViewTurnedByAFixedAngleCrabsByItAndDoesNotTurn) {
    const std::vector<WalkFrame> frames = straightWalk(5.0);
    const ViewMotionSummary s = summariseViewMotion(frames, std::vector<double>(frames.size(), 12.0));
    EXPECT_NEAR(s.crabMedian, 12.0, 1e-9);
    EXPECT_NEAR(s.crabWorst, 12.0, 1e-9);
    EXPECT_NEAR(s.turnMedian, 0.0, 1e-9);
    EXPECT_NEAR(s.turnP90, 0.0, 1e-9);
    EXPECT_EQ(s.turnUndetectedFraction, 1.0);
}

TEST(ViewMotion, AViewTurningAtTenDegreesAMetreIsReportedSoAndAboveTheThreshold) {
    const std::vector<WalkFrame> frames = straightWalk(6.0);
    std::vector<double> yaws;
    for (const WalkFrame& f : frames) yaws.push_back(170.0 + 10.0 * f.physicalPosition.x);  // past 180: unwrapped
    const ViewMotionSummary s = summariseViewMotion(frames, yaws);
    EXPECT_NEAR(s.turnMedian, 10.0, 1e-6);
    EXPECT_NEAR(s.turnP90, 10.0, 1e-6);
    EXPECT_EQ(s.turnUndetectedFraction, 0.0);
    EXPECT_NEAR(s.crabWorst, 180.0, 1e-6);  // at 1 m the view looks straight back along the walk
}

TEST(ViewMotion, AWalkShorterThanAMetreHasNoTurnFigure) {
    const std::vector<WalkFrame> frames = straightWalk(0.5);
    const ViewMotionSummary s = summariseViewMotion(frames, std::vector<double>(frames.size(), 0.0));
    EXPECT_EQ(s.turnMedian, 0.0);
    EXPECT_EQ(s.turnUndetectedFraction, 0.0);
    EXPECT_EQ(s.crabMedian, 0.0);
}

}  // namespace
}  // namespace foldvr
