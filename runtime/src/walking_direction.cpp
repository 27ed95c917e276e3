#include "foldvr/runtime/walking_direction.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace foldvr {

void WalkingDirection::moved(glm::dvec2 physicalStep) {
    if (!std::isfinite(physicalStep.x) || !std::isfinite(physicalStep.y)) return;
    if (glm::length(physicalStep) > kJumpMetres) {
        reset();
        return;
    }
    pending_ += physicalStep;
    const double length = glm::length(pending_);
    if (!(length >= kCountedMetres)) return;
    sum_ = sum_ * std::exp(-length / kMemoryMetres) + pending_;
    pending_ = glm::dvec2(0.0);
}

double WalkingDirection::confidence() const { return std::min(1.0, glm::length(sum_) / (0.5 * kMemoryMetres)); }

}  // namespace foldvr
