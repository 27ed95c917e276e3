// The Quad tool (tools.h): four clicks (snapped) make a quad, one undoable edit.
#include <vector>

#include "gui/tools/tools.h"

namespace foldvr::gui {
namespace {

class QuadTool final : public TopViewTool {
public:
    const char* name() const override { return "Quad"; }

    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override {
        if (!pointer.pressed) return;
        corners_.push_back(canvas.snapped(doc, pointer.world));
        if (corners_.size() < 4) return;
        canvas.run(doc, addQuad({corners_[0], corners_[1], corners_[2], corners_[3]}));
        corners_.clear();
    }
    void cancel() override { corners_.clear(); }

    void drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer, ImDrawList* list) const override {
        if (corners_.empty() && !pointer.hovered) return;
        std::vector<ImVec2> points;
        for (const glm::dvec2& c : corners_) points.push_back(canvas.toScreen(c));
        points.push_back(canvas.toScreen(canvas.snapped(doc, pointer.world)));
        list->AddPolyline(points.data(), int(points.size()), kToolPreviewColour, ImDrawFlags_None, 2.0f);
        for (const ImVec2& p : points) list->AddCircleFilled(p, 3.0f, kToolPreviewColour);
    }

private:
    std::vector<glm::dvec2> corners_;  // clicked so far
};

}  // namespace

std::unique_ptr<TopViewTool> makeQuadTool() { return std::make_unique<QuadTool>(); }

}  // namespace foldvr::gui
