// The Split tool (tools.h): a click on an edge splits its quad through that edge's midpoint, one undoable edit.
#include "gui/tools/tools.h"

namespace foldvr::gui {
namespace {

class SplitTool final : public TopViewTool {
public:
    const char* name() const override { return "Split"; }

    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override {
        if (!pointer.pressed) return;
        const TopViewCanvas::EdgePick e = canvas.pickEdge(doc, pointer.screen, false);
        if (e.face >= 0) canvas.run(doc, splitQuad(e.face, e.edge));
    }
    void cancel() override {}

    void drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer, ImDrawList* list) const override {
        if (!pointer.hovered) return;
        const TopViewCanvas::EdgePick e = canvas.pickEdge(doc, pointer.screen, false);
        if (e.face >= 0) list->AddLine(canvas.toScreen(doc.vertex(e.v0)), canvas.toScreen(doc.vertex(e.v1)), kToolPreviewColour, 3.0f);
    }
};

}  // namespace

std::unique_ptr<TopViewTool> makeSplitTool() { return std::make_unique<SplitTool>(); }

}  // namespace foldvr::gui
