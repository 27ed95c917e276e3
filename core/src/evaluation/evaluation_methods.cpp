// The method comparison (evaluation_methods.h).
#include "foldvr/core/evaluation/evaluation_methods.h"

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

SteerToCenterResult simulateEvaluationWalk(const Project& project, const NavMesh& navmesh, double& seconds) {
    SteerToCenterParameters parameters;
    parameters.stepLength = project.walk.speed / project.walk.frameRate;
    const auto start = std::chrono::steady_clock::now();
    SteerToCenterResult r = simulateSteerToCenter(coveringPath(navmesh), project.space, parameters);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

MethodRow foldingRow(size_t index, const RunMetrics& metrics, double seconds) {
    FOLDVR_CHECK(index < 4, "rows 0 to 3 are the foldings");
    MethodRow row;
    row.key = kMethodKeys[index];
    row.label = kMethodLabels[index];
    row.metrics = metrics;
    row.resetsPer100m = 0.0;
    row.translationGainMean = metrics.path.gainMean;
    row.translationGainInside = metrics.path.gainInsideThresholds;
    row.seconds = seconds;
    return row;
}

MethodRow steerToCenterRow(const SteerToCenterResult& walk, double seconds) {
    MethodRow row;
    row.key = kMethodKeys[4];
    row.label = kMethodLabels[4];
    row.resetsPer100m = walk.resetsPer100m;
    row.translationGainMean = walk.translationGain;
    row.translationGainInside = 1.0;  // a gain of 1 lies inside [0.86, 1.26] at every step
    row.seconds = seconds;
    return row;
}

MethodRow projectFoldingRow(const RunMetrics& metrics, double seconds, bool featureGuidance) {
    MethodRow row = foldingRow(3, metrics, seconds);
    row.key = featureGuidance ? "isometric_walking_fg" : "isometric_walking";
    row.label = featureGuidance ? "isometric + walking, FG" : "isometric + walking";
    return row;
}

size_t crumpledPairs(const RunMetrics& m) { return size_t(std::lround(m.path.crumpledFraction * double(m.path.all.pairs))); }

std::string methodTimingsJson(const EvaluationResult& result) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const MethodRow& row : result.methods)
        rows.push_back({{"key", row.key},
                        {"label", row.label},
                        {"seconds", row.seconds >= 0.0 ? nlohmann::ordered_json(row.seconds) : nlohmann::ordered_json(nullptr)}});
    return nlohmann::ordered_json{{"format", "foldvr-timings"}, {"version", 1}, {"project", result.name}, {"methods", rows}}.dump(2) +
           "\n";
}

}  // namespace foldvr
