#include "foldvr/core/metrics/path_metrics.h"

#include <algorithm>
#include <limits>

#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

void add(AngleStatistics& s, double degrees) {
    s.average += degrees;
    s.maximum = std::max(s.maximum, degrees);
    ++s.pairs;
}

void finish(AngleStatistics& s) {
    if (s.pairs) s.average /= double(s.pairs);
}

}  // namespace

PathDistortion measurePathDistortion(const MassSpringSystem& system, const std::vector<double>& pairAngleChange,
                                     const std::vector<double>& springLengthRatio, const std::vector<double>& sensitivity,
                                     const EvaluationParameters& thresholds, size_t flippedQuads, size_t degenerateQuads) {
    FOLDVR_CHECK(pairAngleChange.size() == system.pairs.size(), "one angle change per spring pair");
    FOLDVR_CHECK(springLengthRatio.size() == system.springs.size(), "one length ratio per spring");
    FOLDVR_CHECK(sensitivity.empty() || sensitivity.size() == system.massCount(), "one sensitivity per mass");
    PathDistortion d;
    const double medianSensitivity = median(sensitivity);
    size_t crumpled = 0;
    for (size_t p = 0; p < system.pairs.size(); ++p) {
        const double angle = pairAngleChange[p];
        add(d.all, angle);
        if (!sensitivity.empty() && sensitivity[size_t(system.pairs[p].centre)] >= medianSensitivity) add(d.highSensitivity, angle);
        crumpled += angle > thresholds.crumpleAngleDegrees;
    }
    finish(d.all);
    finish(d.highSensitivity);
    d.crumpledFraction = system.pairs.empty() ? 0.0 : double(crumpled) / double(system.pairs.size());
    if (!springLengthRatio.empty()) {
        // Translation gain is virtual / physical distance (Steinicke et al. 2010), the inverse of the stored
        // physical / virtual spring length ratio. A spring folded to nothing has an unbounded gain: it is capped
        // at kCollapsedSpringGain so that means stay finite and the spring still counts as outside the thresholds.
        d.gainMin = std::numeric_limits<double>::max();
        size_t inside = 0;
        for (double ratio : springLengthRatio) {
            const double g = ratio > 1.0 / kCollapsedSpringGain ? 1.0 / ratio : kCollapsedSpringGain;
            d.gainMean += g;
            d.gainMin = std::min(d.gainMin, g);
            d.gainMax = std::max(d.gainMax, g);
            inside += g >= thresholds.gainLow && g <= thresholds.gainHigh;
        }
        d.gainMean /= double(springLengthRatio.size());
        d.gainInsideThresholds = double(inside) / double(springLengthRatio.size());
    }
    d.flippedQuads = flippedQuads;
    d.degenerateQuads = degenerateQuads;
    return d;
}

double reductionPercent(double without, double with) { return without > 0.0 ? (without - with) / without * 100.0 : 0.0; }

}  // namespace foldvr
