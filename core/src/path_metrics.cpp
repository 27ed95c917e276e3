#include "foldvr/path_metrics.h"

#include <algorithm>

#include "foldvr/distortion_metrics.h"
#include "foldvr/errors.h"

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
        d.gainMin = *std::min_element(springLengthRatio.begin(), springLengthRatio.end());
        d.gainMax = *std::max_element(springLengthRatio.begin(), springLengthRatio.end());
        size_t inside = 0;
        for (double g : springLengthRatio) {
            d.gainMean += g;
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
