#pragma once
// The Steer-to-Center baseline (Razzaque's redirected walking as OpenRDW implements it, re-implemented
// here): a simulated walker follows a virtual path while rotation and curvature gains steer its physical heading
// toward the centre of P, and a 2:1-turn reset (the user turns 180 degrees physically while the view turns 360)
// reverses it wherever the next step would enter the reset buffer along P's walls.
//
// Per virtual turn of angle a at a path vertex the walker turns a / (1 + g) physically, g the minimum rotation gain
// (a larger physical turn) when a turns toward the centre, the maximum (a smaller one) when it turns away. Per step
// of length d along a straight segment the physical heading turns toward the centre by d / r (r the curvature
// radius), never past the centre's direction. Translation is not scaled: OpenRDW's S2C steers with rotation and
// curvature only, so its translation gain is 1 (the limits below are reported, not applied).
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/project/physical_space.h"
#include "foldvr/core/scene/image.h"

namespace foldvr {

struct SteerToCenterParameters {  // OpenRDW's defaults
    double maxTranslationGain = 0.26, minTranslationGain = -0.14;  // bounds only: S2C does not scale translation
    double maxRotationGain = 0.49, minRotationGain = -0.2;         // virtual / physical rotation - 1
    double curvatureRadius = 7.5;  // metres
    double resetBuffer = 0.5;      // metres from P's walls
    double stepLength = 0.04;      // metres per simulated step (1.2 m/s at 30 frames per second)
};

struct SteerToCenterResult {
    std::vector<glm::dvec2> physical;   // physical top-view position after every step, starting at P's centre
    std::vector<glm::dvec2> resetsAt;   // physical positions of the resets
    double virtualDistance = 0.0;       // metres walked (= physical distance: translation gain 1)
    double resetsPer100m = 0.0;
    double rotationGainMean = 0.0;      // mean |g| over the turns of the path (0 when it has none)
    double rotationGainMax = 0.0;       // largest |g| applied
    double curvatureMean = 0.0;         // mean |curvature| injected per metre walked, 1/m
    double curvatureMax = 0.0;          // 1/m
    double translationGain = 1.0;
    double maxOutside = 0.0;            // metres the walker got outside P (0 unless the path starts outside)
};

// `path`: virtual top-view points (the walkthrough's path); the walker starts at P's centre facing along its first
// segment. Throws InternalError for a non-positive step or radius.
SteerToCenterResult simulateSteerToCenter(const std::vector<glm::dvec2>& path, const PhysicalSpace& space,
                                          const SteerToCenterParameters& parameters = {});

// The physical trajectory in P (white), older steps darker, resets in red, with the reset count, `heightPx` tall.
ImageRGBA8 steerToCenterTrajectoryImage(const PhysicalSpace& space, const SteerToCenterResult& result, int heightPx);

}  // namespace foldvr
