#include "foldvr/runtime/walking_direction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace foldvr {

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
    shortSum_ = shortSum_ * std::exp(-length / kShortMemoryMetres) + step;
    pending_ = pendingPhysical_ = glm::dvec2(0.0);
}

void WalkingDirection::faced(glm::dvec2 virtualHeading) {
    const double length = glm::length(virtualHeading);
    if (sum_ != glm::dvec2(0.0) || !(length > 0.0) || !std::isfinite(length)) return;
    sum_ = virtualHeading * (0.5 * kMemoryMetres / length);
    shortSum_ = virtualHeading * (0.5 * kShortMemoryMetres / length);
}

glm::dvec2 WalkingDirection::weighted() const {
    if (glm::length(sum_) == 0.0 || glm::length(shortSum_) == 0.0) return sum_;
    const double longAngle = std::atan2(sum_.y, sum_.x);
    const double difference = std::remainder(std::atan2(shortSum_.y, shortSum_.x) - longAngle, 2.0 * std::numbers::pi);
    const double sharp = kSharpTurnDegrees * std::numbers::pi / 180.0;
    const double correction = kMemoryMetres / (kMemoryMetres - kShortMemoryMetres) * std::max(0.0, 1.0 - std::abs(difference) / sharp);
    const double angle = longAngle + correction * difference;
    return glm::length(sum_) * glm::dvec2(std::cos(angle), std::sin(angle));
}

double WalkingDirection::confidence() const { return std::min(1.0, glm::length(sum_) / (0.5 * kMemoryMetres)); }

}  // namespace foldvr
