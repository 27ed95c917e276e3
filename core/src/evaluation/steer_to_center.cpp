// The simulated Steer-to-Center walker (steer_to_center.h).
#include "foldvr/core/evaluation/steer_to_center.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

double wrap(double a) { return std::remainder(a, 2 * M_PI); }  // into [-pi, pi]
glm::dvec2 direction(double heading) { return {std::cos(heading), std::sin(heading)}; }
double headingOf(glm::dvec2 d) { return std::atan2(d.y, d.x); }

// Distance of p outside P shrunk by `inset` (0 inside the shrunk rectangle).
double outsideInset(const PhysicalSpace& space, glm::dvec2 p, double inset) {
    const glm::dvec2 l = space.toLocal(p);
    const double ex = std::max(0.0, std::abs(l.x) - (space.width / 2 - inset));
    const double ez = std::max(0.0, std::abs(l.y) - (space.depth / 2 - inset));
    return std::sqrt(ex * ex + ez * ez);
}

}  // namespace

SteerToCenterResult simulateSteerToCenter(const std::vector<glm::dvec2>& path, const PhysicalSpace& space,
                                          const SteerToCenterParameters& g) {
    FOLDVR_CHECK(g.stepLength > 0 && g.curvatureRadius > 0, "step length and curvature radius must be positive");
    FOLDVR_CHECK(g.minRotationGain > -1.0, "a rotation gain of -1 or less would stop physical turns");
    SteerToCenterResult r;
    glm::dvec2 p = space.centre;
    r.physical.push_back(p);
    double heading = 0.0;  // physical, radians in the top view
    double previousVirtual = 0.0;
    bool started = false;
    double curvatureSum = 0.0;
    double rotationGainSum = 0.0;
    size_t turns = 0;
    // +1 when P's centre is to the left of the heading (counter-clockwise in the top view), -1 to the right.
    const auto towardCentre = [&] {
        const glm::dvec2 d = direction(heading), c = space.centre - p;
        return d.x * c.y - d.y * c.x >= 0 ? 1.0 : -1.0;
    };
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        const glm::dvec2 segment = path[i + 1] - path[i];
        const double length = std::sqrt(segment.x * segment.x + segment.y * segment.y);
        if (length <= 0.0) continue;
        const double virtualHeading = headingOf(segment);
        if (!started) {
            heading = virtualHeading;
            started = true;
        } else if (const double turn = wrap(virtualHeading - previousVirtual); turn != 0.0) {
            // Rotation gain: turning toward the centre is amplified physically, turning away is damped.
            const bool helps = (turn > 0) == (towardCentre() > 0);
            const double gain = helps ? g.minRotationGain : g.maxRotationGain;
            heading = wrap(heading + turn / (1.0 + gain));
            rotationGainSum += std::abs(gain);
            r.rotationGainMax = std::max(r.rotationGainMax, std::abs(gain));
            ++turns;
        }
        previousVirtual = virtualHeading;
        for (double walked = 0.0; walked < length;) {
            const double step = std::min(g.stepLength, length - walked);
            walked += step;
            // Curvature gain: the virtual path stays straight while the physical heading bends toward the centre,
            // at most by the angle still between them.
            const glm::dvec2 toCentre = space.centre - p;
            const double offCentre = std::abs(wrap(headingOf(toCentre) - heading));
            const double bend = glm::length(toCentre) > 1e-9 ? std::min(step / g.curvatureRadius, offCentre) : 0.0;
            heading = wrap(heading + towardCentre() * bend);
            curvatureSum += bend;
            r.curvatureMax = std::max(r.curvatureMax, bend / step);
            glm::dvec2 next = p + step * direction(heading);
            // 2:1-turn reset where the step would go deeper into the buffer along the walls.
            const double depthNow = outsideInset(space, p, g.resetBuffer);
            const double depthNext = outsideInset(space, next, g.resetBuffer);
            if (depthNext > 0.0 && depthNext > depthNow) {
                heading = wrap(heading + M_PI);
                r.resetsAt.push_back(p);
                next = p + step * direction(heading);
            }
            p = next;
            r.physical.push_back(p);
            r.maxOutside = std::max(r.maxOutside, space.distanceOutside(p));
            r.virtualDistance += step;
        }
    }
    r.resetsPer100m = r.virtualDistance > 0 ? 100.0 * double(r.resetsAt.size()) / r.virtualDistance : 0.0;
    r.rotationGainMean = turns > 0 ? rotationGainSum / double(turns) : 0.0;
    r.curvatureMean = r.virtualDistance > 0 ? curvatureSum / r.virtualDistance : 0.0;
    return r;
}

}  // namespace foldvr
