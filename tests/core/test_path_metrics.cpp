#include <gtest/gtest.h>

#include "foldvr/core/metrics/path_metrics.h"

using namespace foldvr;

namespace {

// Three masses in a row: two springs, one pair centred on the middle mass; a fourth mass off to the side with a
// second pair, so that the median of S splits them.
MassSpringSystem tinySystem() {
    MassSpringSystem s;
    s.rest = {{0, 0}, {1, 0}, {2, 0}, {1, 1}};
    s.springs = {{0, 1}, {1, 2}, {1, 3}};
    s.restLength = {1, 1, 1};
    s.pairs = {{1, 0, 2, 3.14159}, {1, 0, 3, 1.5708}, {0, 1, 1, 0.0}};
    s.levels = {0, 0, 0, 0};
    return s;
}

}  // namespace

TEST(PathMetrics, AveragesMaximaAndTheHighSensitivityHalf) {
    const MassSpringSystem s = tinySystem();
    EvaluationParameters t;
    // S = 0, 10, 0, 1: the top half is masses 1 and 3. Pairs 0 and 1 centre on mass 1, pair 2 on mass 0.
    const PathDistortion d = measurePathDistortion(s, {10.0, 30.0, 95.0}, {1.0, 0.5, 1.2}, {0.0, 10.0, 0.0, 1.0}, t);
    EXPECT_NEAR(d.all.average, 45.0, 1e-12);
    EXPECT_DOUBLE_EQ(d.all.maximum, 95.0);
    EXPECT_EQ(d.highSensitivity.pairs, 2u);
    EXPECT_NEAR(d.highSensitivity.average, 20.0, 1e-12);
    EXPECT_DOUBLE_EQ(d.highSensitivity.maximum, 30.0);
    EXPECT_NEAR(d.crumpledFraction, 1.0 / 3.0, 1e-12);
    // Length ratios (physical / virtual) 1, 0.5, 1.2 are gains (virtual / physical) 1, 2, 1 / 1.2.
    EXPECT_NEAR(d.gainMean, (1.0 + 2.0 + 1.0 / 1.2) / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(d.gainMin, 1.0 / 1.2);
    EXPECT_DOUBLE_EQ(d.gainMax, 2.0);
    EXPECT_NEAR(d.gainInsideThresholds, 1.0 / 3.0, 1e-12);  // only 1.0 lies in [0.86, 1.26]; 1 / 1.2 = 0.833 does not
}

TEST(PathMetrics, ACollapsedSpringHasTheCappedGain) {
    const MassSpringSystem s = tinySystem();
    const PathDistortion d = measurePathDistortion(s, {0.0, 0.0, 0.0}, {1.0, 0.0, 1.0}, {}, EvaluationParameters{});
    EXPECT_DOUBLE_EQ(d.gainMax, kCollapsedSpringGain);
    EXPECT_DOUBLE_EQ(d.gainMin, 1.0);
    EXPECT_NEAR(d.gainInsideThresholds, 2.0 / 3.0, 1e-12);
}

TEST(PathMetrics, ReductionPercent) {
    EXPECT_DOUBLE_EQ(reductionPercent(20.0, 15.0), 25.0);
    EXPECT_DOUBLE_EQ(reductionPercent(0.0, 5.0), 0.0);
    EXPECT_LT(reductionPercent(10.0, 12.0), 0.0);
}
