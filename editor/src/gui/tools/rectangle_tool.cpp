// The Rectangle tool (tools.h): a drag (snapped) makes an axis-aligned rectangle of grid quads, one undoable edit.
#include "gui/tools/tools.h"

namespace foldvr::gui {
namespace {

class RectangleTool final : public TopViewTool {
public:
    const char* name() const override { return "Rectangle"; }

    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override {
        if (pointer.pressed) start_ = canvas.snapped(doc, pointer.world);
        if (!start_ || !pointer.released) return;
        const glm::dvec2 end = canvas.snapped(doc, pointer.world);
        if (end.x != start_->x && end.y != start_->y) canvas.run(doc, addRectangle(*start_, end));
        start_.reset();
    }
    void cancel() override { start_.reset(); }

    void drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer, ImDrawList* list) const override {
        if (start_) list->AddRect(canvas.toScreen(*start_), canvas.toScreen(canvas.snapped(doc, pointer.world)), kToolPreviewColour, 0, 0, 2.0f);
    }

private:
    std::optional<glm::dvec2> start_;
};

}  // namespace

std::unique_ptr<TopViewTool> makeRectangleTool() { return std::make_unique<RectangleTool>(); }

}  // namespace foldvr::gui
