#pragma once
// Path and walking distortion of a folding (docs/pipeline.md "Metrics"; the paper's Table 1), from the mass-spring
// state.
#include <vector>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/parameters.h"

namespace foldvr {

// The gain reported for a spring folded to (almost) zero length, whose true gain is unbounded.
inline constexpr double kCollapsedSpringGain = 1e6;

struct AngleStatistics {
    double average = 0.0;  // degrees
    double maximum = 0.0;  // degrees
    size_t pairs = 0;      // spring pairs counted
};

struct PathDistortion {
    AngleStatistics all;             // every spring pair
    AngleStatistics highSensitivity; // pairs centred on a mass whose S_i is in the top 50 % (S_i >= the median)
    // Walking distortion: translation gain = virtual / physical spring length (Steinicke et al. 2010).
    double gainMean = 0.0, gainMin = 0.0, gainMax = 0.0;
    double gainInsideThresholds = 0.0;  // fraction of springs with gain in [gainLow, gainHigh]
    double crumpledFraction = 0.0;      // fraction of pairs turned by more than crumpleAngleDegrees
    size_t flippedQuads = 0, degenerateQuads = 0;
};

// `pairAngleChange` in degrees per SpringPair, `springLengthRatio` per spring, `sensitivity` S_i per mass.
PathDistortion measurePathDistortion(const MassSpringSystem& system, const std::vector<double>& pairAngleChange,
                                     const std::vector<double>& springLengthRatio, const std::vector<double>& sensitivity,
                                     const EvaluationParameters& thresholds, size_t flippedQuads = 0,
                                     size_t degenerateQuads = 0);

// Percentage by which `with` lowers `without` ((without - with) / without x 100; 0 when without is 0).
double reductionPercent(double without, double with);

}  // namespace foldvr
