#include "foldvr/runtime/walking_direction.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace foldvr {

void WalkingDirection::moved(glm::dvec2 physicalStep) {
    const double length = glm::length(physicalStep);
    if (!(length > 0.0) || !std::isfinite(length)) return;
    sum_ = sum_ * std::exp(-length / kMemoryMetres) + physicalStep;
}

double WalkingDirection::confidence() const { return std::min(1.0, glm::length(sum_) / (0.5 * kMemoryMetres)); }

}  // namespace foldvr
