// The S2C walker's physical trajectory as a picture (steer_to_center.h), for `foldvr simulate` and the report.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <glm/common.hpp>

#include "foldvr/core/evaluation/steer_to_center.h"
#include "foldvr/core/scene/plan_canvas.h"

namespace foldvr {

ImageRGBA8 steerToCenterTrajectoryImage(const PhysicalSpace& space, const SteerToCenterResult& r, int heightPx) {
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    const auto corners = space.corners();
    for (const glm::dvec2& c : corners) lo = glm::min(lo, c), hi = glm::max(hi, c);
    PlanCanvas canvas(lo - 0.25, hi + 0.25, heightPx);
    canvas.polygon({corners.begin(), corners.end()}, {255, 255, 255, 255}, 2);
    // Older steps darker, so the latest laps stay readable.
    for (size_t i = 1; i < r.physical.size(); ++i) {
        const auto shade = std::uint8_t(60 + 160 * double(i) / double(r.physical.size()));
        canvas.line(r.physical[i - 1], r.physical[i], {shade, std::uint8_t(shade / 2 + 60), 255, 255});
    }
    for (const glm::dvec2& p : r.resetsAt) canvas.disc(p, 2, {255, 80, 60, 255});
    char text[160];
    std::snprintf(text, sizeof text, "S2C: %.0f m walked, %zu resets (%.1f per 100 m)", r.virtualDistance,
                  r.resetsAt.size(), r.resetsPer100m);
    canvas.text({12, 24}, text, {230, 230, 230, 255});
    return canvas.image();
}

}  // namespace foldvr
