// The steered walk (steered_walk.h).
#include "foldvr/core/redirection/steered_walk.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/rigid_view.h"

namespace foldvr {
namespace {

// Metres of the route behind and ahead of the visitor's progress searched for their closest point: ahead far
// enough for a frame's walk, not so far that the way back from a dead end (which lies beside the way in) is found
// before the end is reached.
constexpr double kSearchBehindMetres = 0.25;
constexpr double kSearchAheadMetres = 1.0;
// A visitor whose progress along the route has not grown by a step's length for this long is lost there (held at the
// edge of M' where the route leads on elsewhere): the walk ends, its end not reached.
constexpr double kLostSeconds = 20.0;
constexpr double kProgressStepMetres = 0.5;
constexpr double kWalkingFraction = 0.5;  // of a full step per frame: less is turning on the spot
constexpr double kArrivedMetres = 0.05;  // within this of the route's end (along it), the walk is done

// The route by arc length.
class Polyline {
public:
    explicit Polyline(const std::vector<glm::dvec2>& points) : points_(points), along_(points.size(), 0.0) {
        for (size_t i = 1; i < points.size(); ++i) along_[i] = along_[i - 1] + glm::length(points[i] - points[i - 1]);
    }
    double length() const { return along_.back(); }
    glm::dvec2 at(double s) const {
        s = std::clamp(s, 0.0, length());
        const size_t i = size_t(std::upper_bound(along_.begin(), along_.end(), s) - along_.begin());
        if (i >= points_.size()) return points_.back();
        const double span = along_[i] - along_[i - 1];
        return span > 0.0 ? points_[i - 1] + (points_[i] - points_[i - 1]) * ((s - along_[i - 1]) / span) : points_[i];
    }
    // Pure pursuit's target, as arc length: the first point of the route past `from` at least `radius` from p (the
    // route's end when none is), searched in steps of a tenth of the radius. Never closer than the radius, so the
    // visitor cannot circle a point they stand beside (where the route winds within the radius, it is cut).
    double pointAhead(glm::dvec2 p, double from, double radius) const {
        const double step = 0.1 * radius;
        for (double s = from; s < length(); s += step)
            if (glm::length(at(s) - p) >= radius) return s;
        return length();
    }
    // The arc length of the point of the route closest to p among those within [from, to].
    double closest(glm::dvec2 p, double from, double to) const {
        double best = from, bestDistance = glm::length(at(from) - p);
        // The segments reaching into [from, to], from the one that holds `from`.
        size_t i = std::max<size_t>(1, size_t(std::lower_bound(along_.begin(), along_.end(), from) - along_.begin()));
        for (; i < points_.size() && along_[i - 1] <= to; ++i) {
            const glm::dvec2 a = points_[i - 1], d = points_[i] - a;
            const double dd = glm::dot(d, d);
            const double t = dd > 0.0 ? std::clamp(glm::dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
            const double s = along_[i - 1] + t * (along_[i] - along_[i - 1]), kept = std::clamp(s, from, to);
            const double distance = glm::length((kept == s ? a + t * d : at(kept)) - p);
            if (distance < bestDistance) best = kept, bestDistance = distance;
        }
        return best;
    }

private:
    std::vector<glm::dvec2> points_;
    std::vector<double> along_;
};

double wrapDegrees(double a) { return std::remainder(a, 360.0); }

}  // namespace

std::vector<WalkFrame> steerAlong(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& route, double speed,
                                  double frameRate, const ViewYawFunction& viewYaw, const SteeringParameters& steering) {
    FOLDVR_CHECK(speed > 0 && frameRate > 0, "walking speed and frame rate must be positive");
    FOLDVR_CHECK(steering.lookAheadMetres > 0 && steering.maxTurnDegreesPerSecond > 0, "steering needs a look-ahead and a turn rate");
    std::vector<WalkFrame> frames;
    if (route.size() < 2) return frames;
    const Polyline line(route);
    if (!(line.length() > 0.0)) return frames;
    const int startQuad = navmesh.locate(route[0]);
    FOLDVR_CHECK(startQuad >= 0, "the steered walk starts on M");
    // The runtime's tracker, as an engine drives it: the visitor walks the room where they like, and off M' it holds
    // them on their own layer (tracker.h). PreviewWalk refuses such steps instead, the editor's keys' rule.
    Tracker tracker(navmesh.quadMesh(), map, startQuad);
    // From the route's start, the head along the map's image of the route's first direction.
    const glm::dvec2 firstDirection = line.at(std::min(line.length(), steering.lookAheadMetres)) - route[0];
    glm::dvec2 physical = map.map(route[0]);
    double physicalYaw = yawOf(map.jacobian(route[0]) * firstDirection);
    Tracker::Result tracked = tracker.update(physical);
    tracker.faced(virtualYawDegrees(map, tracked.virtualPosition, physicalYaw));
    const double dt = 1.0 / frameRate, maxTurn = steering.maxTurnDegreesPerSecond * dt;
    const size_t maxFrames = size_t(std::ceil(4.0 * line.length() / speed * frameRate)) + 1;
    double progress = 0.0, targetAlong = 0.0, virtualYaw = yawOf(firstDirection);
    const auto seenYaw = [&](const Tracker::Result& at, double headYaw) {
        return viewYaw ? viewYaw(at.quad, at.virtualPosition, headYaw, tracker.walking()) : virtualYawDegrees(map, at.virtualPosition, headYaw);
    };
    double lastProgress = 0.0, lastProgressTime = 0.0;
    for (size_t frame = 0; frame < maxFrames; ++frame) {
        // Up to the target at least: once it lies on a dead end's way back, the visitor has turned back there.
        progress = std::max(progress, line.closest(tracked.virtualPosition, std::max(0.0, progress - kSearchBehindMetres),
                                                   std::max(progress + kSearchAheadMetres, targetAlong)));
        const double time = double(frame) * dt;
        if (progress >= lastProgress + kProgressStepMetres) lastProgress = progress, lastProgressTime = time;
        WalkFrame f;
        f.time = time;
        f.virtualPosition = tracked.virtualPosition;
        f.virtualYawDegrees = virtualYaw;
        f.physicalPosition = physical;
        f.physicalYawDegrees = physicalYaw;
        f.quad = tracked.quad;
        f.walking = tracker.walking();
        frames.push_back(f);
        if (progress >= line.length() - kArrivedMetres || time - lastProgressTime > kLostSeconds) break;
        // The target only moves on along the route: where two points ahead are as far (a dead end's way in and way
        // back), it does not swap between them as the visitor turns.
        targetAlong = std::max(targetAlong, line.pointAhead(tracked.virtualPosition, progress, steering.lookAheadMetres));
        const glm::dvec2 target = line.at(targetAlong);
        // Where that point appears in the visitor's view, relative to the middle of it. Held off M', the scene stops
        // moving under their feet: they walk back to where it stopped (its place in the room), not on into the void.
        double offMiddle = 0.0;
        if (!tracked.onMesh) {
            const glm::dvec2 toHeld = map.mapFrom(tracked.quad, tracked.virtualPosition) - physical;
            if (glm::length(toHeld) > 1e-9) offMiddle = wrapDegrees(yawOf(toHeld) - physicalYaw);
        } else if (viewYaw) {
            const glm::dvec2 toTarget = target - tracked.virtualPosition;
            if (glm::length(toTarget) > 1e-9) offMiddle = wrapDegrees(yawOf(toTarget) - seenYaw(tracked, physicalYaw));
        } else {
            const glm::dvec2 toTarget = map.mapFrom(tracked.quad, target) - physical;
            if (glm::length(toTarget) > 1e-9) offMiddle = wrapDegrees(yawOf(toTarget) - physicalYaw);
        }
        const double turn = std::clamp(offMiddle, -maxTurn, maxTurn);
        // Slower the farther the point lies off the middle, on the spot while it is beside or behind them.
        const double forward = speed * dt * std::max(0.0, std::cos((offMiddle - turn) * M_PI / 180.0));
        physicalYaw = wrapDegrees(physicalYaw + turn);
        physical += forward * headingOf(physicalYaw);
        const glm::dvec2 before = tracked.virtualPosition;
        tracked = tracker.update(physical);
        const glm::dvec2 moved = tracked.virtualPosition - before;
        // Walking, the way they move in the scene at this pose: the heading they walk on along, pulled back through
        // the map where they are. The step just walked is no measure of it: its chord runs along the map halfway back,
        // and where the map turns the visitor (a bend of M') that is turned by half the change over a step. Scored
        // against the view at the present pose, it was crab of half the head's turn per frame (1.1-1.3 degrees at 30
        // Hz on the path networks), the simulation's frame rate rather than the view. Held off M', the step itself.
        // Turning on the spot (under half a step's motion), where they look: nothing is seen moving sideways by
        // someone who does not walk.
        if (glm::length(moved) < kWalkingFraction * speed * dt) virtualYaw = seenYaw(tracked, physicalYaw);
        else virtualYaw = tracked.onMesh ? virtualYawDegrees(map, tracked.virtualPosition, physicalYaw) : yawOf(moved);
    }
    return frames;
}

SteeredWalkSummary summariseSteeredWalk(const std::vector<WalkFrame>& frames, const std::vector<glm::dvec2>& route,
                                        const EvaluationParameters& thresholds, const SteeringParameters& steering) {
    SteeredWalkSummary summary;
    if (frames.empty() || route.size() < 2) return summary;
    const Polyline line(route);
    // The gains of each metre walked in the room (the last, shorter one too), weighted by its length.
    std::vector<std::pair<double, double>> metres;  // gain, physical length
    double physical = 0.0, virtualLength = 0.0;
    const auto close = [&] {
        if (physical > 0.0) metres.push_back({virtualLength / physical, physical});
        physical = virtualLength = 0.0;
    };
    for (size_t i = 1; i < frames.size(); ++i) {
        const double p = glm::length(frames[i].physicalPosition - frames[i - 1].physicalPosition);
        const double v = glm::length(frames[i].virtualPosition - frames[i - 1].virtualPosition);
        physical += p, virtualLength += v;
        summary.physicalLength += p, summary.virtualLength += v;
        if (physical >= 1.0) close();
    }
    close();
    double inside = 0.0;
    for (const auto& [gain, length] : metres)
        if (gain >= thresholds.gainLow && gain <= thresholds.gainHigh) inside += length;
    if (summary.physicalLength > 0.0) summary.insideFraction = inside / summary.physicalLength;
    std::sort(metres.begin(), metres.end());
    double below = 0.0;
    for (const auto& [gain, length] : metres)
        if ((below += length) >= 0.5 * summary.physicalLength) {
            summary.gainMedian = gain;
            break;
        }
    std::vector<double> off;
    off.reserve(frames.size());
    for (const WalkFrame& f : frames) off.push_back(glm::length(line.at(line.closest(f.virtualPosition, 0.0, line.length())) - f.virtualPosition));
    std::sort(off.begin(), off.end());
    summary.offRouteMedian = off[off.size() / 2];
    summary.offRouteP90 = off[std::min(off.size() - 1, size_t(0.9 * double(off.size())))];
    summary.offRouteMax = off.back();
    summary.reachedEnd = glm::length(frames.back().virtualPosition - route.back()) <= steering.lookAheadMetres;
    return summary;
}

SteeredWalkSummary steeredRigidViewWalk(const NavMesh& navmesh, const BezierMap& map, const std::vector<glm::dvec2>& route,
                                        const WalkParameters& walk, const EvaluationParameters& thresholds) {
    if (route.size() < 2 || navmesh.locate(route[0]) < 0) return {};
    const RigidView view(navmesh.quadMesh(), map);
    const ViewYawFunction yaw = [&view](int quad, glm::dvec2 position, double physicalYaw, const WalkingDirection& walking) {
        return view.viewYawDegrees(quad, position, physicalYaw, walking);
    };
    return summariseSteeredWalk(steerAlong(navmesh, map, route, walk.speed, walk.frameRate, yaw), route, thresholds);
}

}  // namespace foldvr
