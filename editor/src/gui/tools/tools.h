#pragma once
// The top view's tools, one file each (top_view_tool.h): Select, Quad, Rectangle, Extrude, Split, Weld, Path and
// Space, in toolbar order; and the G / R / S transform of the selection, which works whichever tool is chosen.
#include <memory>
#include <optional>
#include <utility>

#include "foldvr/core/project/physical_space.h"
#include "gui/top_view_tool.h"

namespace foldvr::gui {

std::unique_ptr<TopViewTool> makeSelectTool();
std::unique_ptr<TopViewTool> makeQuadTool();
std::unique_ptr<TopViewTool> makeRectangleTool();
std::unique_ptr<TopViewTool> makeExtrudeTool();
std::unique_ptr<TopViewTool> makeSplitTool();
std::unique_ptr<TopViewTool> makeWeldTool();

// The Space tool moves and resizes P; its result is a room the caller executes as a project edit (the panel never
// writes the project).
class SpaceTool final : public TopViewTool {
public:
    struct RoomEdit {
        PhysicalSpace space;
        bool continuesLast = false;  // the same drag as the last edit
    };
    const char* name() const override { return "Space"; }
    const char* hint() const override { return "drag inside P to move it, a corner to resize it"; }
    void setRoom(const PhysicalSpace& room) { room_ = room; }  // P as the project has it, before handle
    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override;
    void cancel() override { drag_.reset(); }
    void drawPreview(const NavMeshDocument&, const TopViewCanvas&, const ToolPointer&, ImDrawList*) const override {}
    // The room as this frame's drag left it, once; none when it did not move.
    std::optional<RoomEdit> takeRoomEdit() { return std::exchange(edit_, std::nullopt); }
    const std::optional<RoomEdit>& pendingRoomEdit() const { return edit_; }

private:
    PhysicalSpace room_;
    std::optional<int> drag_;  // -1 moves P, 0..3 drags that corner (the opposite one stays)
    PhysicalSpace start_;
    glm::dvec2 press_{0.0};
    bool moved_ = false;  // this drag has made a room edit already (the next ones continue it)
    std::optional<RoomEdit> edit_;
};

// G, R and S (as Blender's grab, rotate and scale) while the pointer is over the view and vertices are selected: the
// selection follows the pointer until a click confirms it (one undoable edit) or Esc / right click cancels.
class SelectionTransform {
public:
    bool active() const { return kind_ != Kind::None; }
    // `toolBusy`: the chosen tool holds the pointer (a drag), so no transform starts.
    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer, bool toolBusy);
    void cancel() { kind_ = Kind::None; }
    glm::dvec2 transformed(const TopViewCanvas& canvas, glm::dvec2 p) const;  // p under the transform in progress
    void drawPreview(const TopViewCanvas& canvas, ImDrawList* list) const;

private:
    enum class Kind { None, Grab, Rotate, Scale };
    Kind kind_ = Kind::None;
    glm::dvec2 centre_{0.0}, start_{0.0};  // the selection's centre, the pointer at the key press
};

}  // namespace foldvr::gui
