#include "foldvr/core/metrics/view_motion.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/rigid_view.h"

namespace foldvr {
namespace {

double wrapDegrees(double a) { return std::remainder(a, 360.0); }

}  // namespace

ViewMotionSummary summariseViewMotion(const std::vector<WalkFrame>& frames, const std::vector<double>& viewYaw) {
    FOLDVR_CHECK(frames.size() == viewYaw.size(), "one view yaw per walk frame");
    ViewMotionSummary s;
    if (frames.empty()) return s;
    std::vector<double> crab(frames.size());
    for (size_t i = 0; i < frames.size(); ++i) crab[i] = std::abs(wrapDegrees(viewYaw[i] - frames[i].virtualYawDegrees));
    s.crabMedian = quantile(crab, 0.5), s.crabP90 = quantile(crab, 0.9), s.crabWorst = *std::max_element(crab.begin(), crab.end());
    // The injected turn (view yaw - head yaw), unwrapped along the walk, and the physical metres walked.
    std::vector<double> injected(frames.size()), walked(frames.size(), 0.0);
    injected[0] = wrapDegrees(viewYaw[0] - frames[0].physicalYawDegrees);
    for (size_t i = 1; i < frames.size(); ++i) {
        const double turn = wrapDegrees(viewYaw[i] - frames[i].physicalYawDegrees);
        injected[i] = injected[i - 1] + wrapDegrees(turn - injected[i - 1]);
        walked[i] = walked[i - 1] + glm::length(frames[i].physicalPosition - frames[i - 1].physicalPosition);
    }
    // Each metre from a frame on: the turn over it.
    std::vector<double> rates;
    for (size_t i = 0, j = 0; i < frames.size(); ++i) {
        while (j < frames.size() && walked[j] - walked[i] < 1.0) ++j;
        if (j == frames.size()) break;
        rates.push_back(std::abs(injected[j] - injected[i]) / (walked[j] - walked[i]));
    }
    if (rates.empty()) return s;
    s.turnMedian = quantile(rates, 0.5), s.turnP90 = quantile(rates, 0.9);
    s.turnUndetectedFraction =
        double(std::count_if(rates.begin(), rates.end(), [](double r) { return r <= kUndetectedViewTurnDegreesPerMetre; })) / double(rates.size());
    return s;
}

ViewMotionSummary rigidViewMotion(const NavMesh& navmesh, const BezierMap& map, const std::vector<WalkFrame>& frames) {
    const RigidView view(navmesh.quadMesh(), map);
    std::vector<double> yaws;
    for (const WalkFrame& f : frames)
        yaws.push_back(view.viewYawDegrees(f.quad >= 0 ? f.quad : map.nearestQuad(f.virtualPosition), f.virtualPosition, f.physicalYawDegrees, f.walking));
    return summariseViewMotion(frames, yaws);
}

}  // namespace foldvr
