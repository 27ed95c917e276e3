// The Space tool (tools.h): drag inside P to move it (snapped), a corner to resize it with the opposite corner kept.
#include <algorithm>
#include <cmath>

#include "gui/tools/tools.h"

namespace foldvr::gui {

void SpaceTool::handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) {
    constexpr float kCornerRadius = 8.0f;  // pixels
    if (pointer.pressed) {
        const auto corners = room_.corners();
        for (int c = 0; c < 4 && !drag_; ++c) {
            const ImVec2 s = canvas.toScreen(corners[size_t(c)]);
            if (std::hypot(s.x - pointer.screen.x, s.y - pointer.screen.y) <= kCornerRadius) drag_ = c;
        }
        if (!drag_ && room_.contains(pointer.world)) drag_ = -1;
        start_ = room_;
        press_ = pointer.world;
        moved_ = false;
    }
    if (!drag_) return;
    PhysicalSpace space = room_;
    if (*drag_ < 0) {
        space.centre = start_.centre + (canvas.snapped(doc, start_.centre + (pointer.world - press_)) - start_.centre);
    } else {
        // The opposite corner stays; width and depth along P's own axes, at least half a metre.
        constexpr double kMinSide = 0.5;
        const glm::dvec2 opposite = start_.toLocal(start_.corners()[size_t((*drag_ + 2) % 4)]);
        const glm::dvec2 dragged = start_.toLocal(canvas.snapped(doc, pointer.world));
        space.width = std::max(kMinSide, std::abs(dragged.x - opposite.x));
        space.depth = std::max(kMinSide, std::abs(dragged.y - opposite.y));
        const glm::dvec2 sign(dragged.x >= opposite.x ? 1.0 : -1.0, dragged.y >= opposite.y ? 1.0 : -1.0);
        space.centre = start_.fromLocal(opposite + 0.5 * sign * glm::dvec2(space.width, space.depth));
    }
    if (space.centre != room_.centre || space.width != room_.width || space.depth != room_.depth) {
        edit_ = RoomEdit{space, moved_};
        moved_ = true;
    }
    if (pointer.released) drag_.reset();
}

}  // namespace foldvr::gui
