#include "foldvr/runtime/walking_direction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace foldvr {
namespace {

// The vector at twice the angle of v, as long as v: a direction and its reverse give the same.
glm::dvec2 doubledAngle(glm::dvec2 v) {
    const double length = glm::length(v);
    if (!(length > 0.0)) return glm::dvec2(0.0);
    return glm::dvec2(v.x * v.x - v.y * v.y, 2.0 * v.x * v.y) / length;
}

}  // namespace

void WalkingDirection::moved(glm::dvec2 virtualStep, glm::dvec2 physicalStep) {
    if (!std::isfinite(virtualStep.x) || !std::isfinite(virtualStep.y) || !std::isfinite(physicalStep.x) ||
        !std::isfinite(physicalStep.y))
        return;
    if (glm::length(physicalStep) > kJumpMetres) {
        reset();
        return;
    }
    pending_ += virtualStep;
    pendingPhysical_ += physicalStep;
    const double length = glm::length(pendingPhysical_);
    if (!(length >= kCountedMetres)) return;
    // The virtual step's direction, as long as the physical one: the weights stay metres walked in the room.
    const double virtualLength = glm::length(pending_);
    const glm::dvec2 step = virtualLength > 0.0 ? pending_ * (length / virtualLength) : glm::dvec2(0.0);
    sum_ = sum_ * std::exp(-length / kMemoryMetres) + step;
    axisSum_ = axisSum_ * std::exp(-length / kMemoryMetres) + doubledAngle(step);
    shortSum_ = shortSum_ * std::exp(-length / kShortMemoryMetres) + step;
    pending_ = pendingPhysical_ = glm::dvec2(0.0);
}

void WalkingDirection::faced(glm::dvec2 virtualHeading) {
    const double length = glm::length(virtualHeading);
    if (sum_ != glm::dvec2(0.0) || axisSum_ != glm::dvec2(0.0) || !(length > 0.0) || !std::isfinite(length)) return;
    sum_ = virtualHeading * (0.5 * kMemoryMetres / length);
    axisSum_ = doubledAngle(sum_);
    shortSum_ = virtualHeading * (0.5 * kShortMemoryMetres / length);
}

glm::dvec2 WalkingDirection::axis() const {
    const double angle = 0.5 * std::atan2(axisSum_.y, axisSum_.x);
    const glm::dvec2 line(std::cos(angle), std::sin(angle));
    return glm::dot(line, sum_) < 0.0 ? -line : line;
}

glm::dvec2 WalkingDirection::weighted() const {
    if (glm::length(axisSum_) > glm::length(sum_)) return glm::length(axisSum_) * axis();
    if (glm::length(sum_) == 0.0 || glm::length(shortSum_) == 0.0) return sum_;
    const double longAngle = std::atan2(sum_.y, sum_.x);
    const double difference = std::remainder(std::atan2(shortSum_.y, shortSum_.x) - longAngle, 2.0 * std::numbers::pi);
    const double sharp = kSharpTurnDegrees * std::numbers::pi / 180.0;
    // From the steady turn's extrapolation (L / (L - l) times the difference) to the short memory itself (1 times
    // it) as the difference grows to a sharp turn's.
    const double fade = std::max(0.0, 1.0 - std::abs(difference) / sharp);
    const double correction = 1.0 + (kMemoryMetres / (kMemoryMetres - kShortMemoryMetres) - 1.0) * fade;
    const double angle = longAngle + correction * difference;
    return glm::length(sum_) * glm::dvec2(std::cos(angle), std::sin(angle));
}

double WalkingDirection::confidence() const {
    return std::min(1.0, std::max(glm::length(sum_), glm::length(axisSum_)) / (0.5 * kMemoryMetres));
}

}  // namespace foldvr
