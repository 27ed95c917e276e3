// The Weld tool (tools.h): click a vertex, then another: the first goes onto the second, one undoable edit.
#include "gui/tools/tools.h"

namespace foldvr::gui {
namespace {

class WeldTool final : public TopViewTool {
public:
    const char* name() const override { return "Weld"; }

    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override {
        if (first_ >= int(doc.mesh().vertices.size())) first_ = -1;  // an undo took it away
        if (!pointer.pressed) return;
        const int v = canvas.pickVertex(doc, pointer.screen);
        if (v >= 0 && first_ < 0) {
            first_ = v;
        } else if (v >= 0 && v != first_) {
            canvas.run(doc, weldVertices(v, first_));  // the first vertex clicked goes onto the second
            first_ = -1;
            canvas.selectedVertices.clear();
            canvas.selectedFaces.clear();
        }
    }
    void cancel() override { first_ = -1; }
    void selectionCleared() override { first_ = -1; }
    void drawPreview(const NavMeshDocument&, const TopViewCanvas&, const ToolPointer&, ImDrawList*) const override {}
    int heldVertex() const override { return first_; }

private:
    int first_ = -1;  // the vertex that goes
};

}  // namespace

std::unique_ptr<TopViewTool> makeWeldTool() { return std::make_unique<WeldTool>(); }

}  // namespace foldvr::gui
