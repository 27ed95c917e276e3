// The top view (top_view_panel.h): the view, the toolbar, the cached picture of the floor plan, mesh and P, and each
// frame's pointer handed to the chosen tool.
#include "gui/top_view_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>

#include "gui/canvas_cache.h"

namespace foldvr::gui {
namespace {

const ImU32 faceFill = IM_COL32(70, 130, 220, 70);
const ImU32 faceEdge = IM_COL32(120, 170, 255, 200);
const ImU32 badFill = IM_COL32(230, 40, 40, 120);
const ImU32 badEdge = IM_COL32(255, 80, 80, 255);
const ImU32 selectedFill = IM_COL32(255, 160, 40, 110);
const ImU32 overlapFill = IM_COL32(240, 60, 200, 120);  // magenta, as the ghosts another fold shows
const ImU32 selectedVertex = IM_COL32(255, 220, 60, 255);
const ImU32 spaceColour = IM_COL32(60, 230, 120, 255);

}  // namespace

TopViewPanel::TopViewPanel(std::function<void(const std::string&)> log) : canvas_(std::move(log)) {
    tools_.push_back(makeSelectTool());
    tools_.push_back(makeQuadTool());
    tools_.push_back(makeRectangleTool());
    tools_.push_back(makeExtrudeTool());
    tools_.push_back(makeSplitTool());
    tools_.push_back(makeWeldTool());
    auto path = std::make_unique<PathTool>();
    path_ = path.get();
    tools_.push_back(std::move(path));
    auto space = std::make_unique<SpaceTool>();
    space_ = space.get();
    tools_.push_back(std::move(space));
}

void TopViewPanel::setBackground(unsigned texture, glm::dvec2 lo, glm::dvec2 hi) {
    background_ = texture;
    backgroundLo_ = lo;
    backgroundHi_ = hi;
}

void TopViewPanel::setOverlay(unsigned texture, glm::dvec2 lo, glm::dvec2 hi, float opacity) {
    overlay_ = texture;
    overlayLo_ = lo;
    overlayHi_ = hi;
    overlayOpacity_ = opacity;
}

void TopViewPanel::frame(glm::dvec2 lo, glm::dvec2 hi) {
    canvas_.centre = (lo + hi) * 0.5;
    const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1.0)) * 1.1;
    canvas_.pixelsPerMetre = std::min(canvas_.canvasSize.x / size.x, canvas_.canvasSize.y / size.y);
    framed_ = canvas_.canvasSize.x > 1;  // the canvas size is known only after the first draw: frame again then
}

void TopViewPanel::clearSelection() {
    canvas_.selectedVertices.clear();
    canvas_.selectedFaces.clear();
    for (const auto& t : tools_) t->selectionCleared();
}

void TopViewPanel::selectFaceAt(const NavMeshDocument& doc, glm::dvec2 p, bool add) {
    const int f = canvas_.pickFace(doc, p);
    if (!add) clearSelection();
    if (f < 0) return;
    toggleIn(canvas_.selectedFaces, f);
    for (int c : doc.mesh().faces[size_t(f)])
        if (!listHas(canvas_.selectedVertices, c)) canvas_.selectedVertices.push_back(c);
}

ToolPointer TopViewPanel::pointerOverCanvas() const {
    const ImGuiIO& io = ImGui::GetIO();
    ToolPointer p;
    p.screen = io.MousePos;
    p.world = canvas_.toWorld(io.MousePos);
    p.hovered = ImGui::IsItemHovered();
    p.pressed = p.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    p.released = ImGui::IsMouseReleased(ImGuiMouseButton_Left);
    p.keys = ImGui::IsWindowFocused() && !io.WantTextInput;
    return p;
}

glm::dvec2 TopViewPanel::drawnVertex(const NavMeshDocument& doc, int v) const {
    const glm::dvec2 p = doc.vertex(v);
    if (transform_.active() && listHas(canvas_.selectedVertices, v)) return transform_.transformed(canvas_, p);
    return tool().movedVertex(doc, canvas_, v).value_or(p);
}

void TopViewPanel::drawToolbar(const NavMeshDocument& doc) {
    for (size_t t = 0; t < tools_.size(); ++t) {
        if (t) ImGui::SameLine();
        if (ImGui::RadioButton(tools_[t]->name(), active_ == t)) {
            for (const auto& other : tools_) other->cancel();
            active_ = t;
        }
        if (tools_[t]->hint() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tools_[t]->hint());
    }
    // The second line: the settings, then the mesh's validity (the tools take the first line's width).
    ImGui::Checkbox("Snap", &canvas_.snap.toGrid);
    canvas_.snap.toVertices = canvas_.snap.toGrid;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputDouble("grid m", &canvas_.snap.gridSize, 0, 0, "%.2f"))
        canvas_.snap.gridSize = std::clamp(canvas_.snap.gridSize, 0.01, 100.0);
    ImGui::SameLine();
    tool().drawSettings();
    ImGui::SameLine();
    const NavMeshReport& report = doc.report();
    if (report.ok())
        ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1), "Valid: %zu quads", doc.mesh().faces.size());
    else
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%zu problems: %s", report.issues.size(), report.issues[0].message.c_str());
}

void TopViewPanel::handleView() {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() &&
        (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0) || ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0)))
        canvas_.centre -= glm::dvec2(io.MouseDelta.x, io.MouseDelta.y) / canvas_.pixelsPerMetre;
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
        // Zoom about the cursor: the point under it stays put.
        const glm::dvec2 before = canvas_.toWorld(io.MousePos);
        canvas_.pixelsPerMetre = std::clamp(canvas_.pixelsPerMetre * std::pow(1.15, double(io.MouseWheel)), 0.5, 2000.0);
        canvas_.centre += before - canvas_.toWorld(io.MousePos);
    }
}

// Esc drops every tool's work in progress; Delete deletes the selected faces, whichever tool is chosen.
void TopViewPanel::handleKeys(NavMeshDocument& doc, const ToolPointer& pointer) {
    if (ImGui::IsWindowFocused() && keyPressed(ImGuiKey_Escape))
        for (const auto& t : tools_) t->cancel();
    if (pointer.keys && keyPressed(ImGuiKey_Delete) && !canvas_.selectedFaces.empty()) {
        canvas_.run(doc, deleteFaces(canvas_.selectedFaces));
        clearSelection();
    }
}

void TopViewPanel::drawGrid(ImDrawList* list) const {
    // The snapping grid, coarsened by tens until its lines are at least 8 pixels apart.
    double step = canvas_.snap.gridSize > 0 ? canvas_.snap.gridSize : 1.0;
    while (step * canvas_.pixelsPerMetre < 8.0) step *= 10.0;
    const ImVec2 min = canvas_.canvasMin, max(min.x + canvas_.canvasSize.x, min.y + canvas_.canvasSize.y);
    const glm::dvec2 lo = canvas_.toWorld(min), hi = canvas_.toWorld(max);
    for (double x = std::floor(lo.x / step) * step; x <= hi.x; x += step) {
        const bool major = std::abs(std::remainder(x, step * 10.0)) < step * 0.5;
        const float sx = canvas_.toScreen({x, 0}).x;
        list->AddLine(ImVec2(sx, min.y), ImVec2(sx, max.y), major ? IM_COL32(90, 90, 100, 160) : IM_COL32(60, 60, 70, 110));
    }
    for (double z = std::floor(lo.y / step) * step; z <= hi.y; z += step) {
        const bool major = std::abs(std::remainder(z, step * 10.0)) < step * 0.5;
        const float sy = canvas_.toScreen({0, z}).y;
        list->AddLine(ImVec2(min.x, sy), ImVec2(max.x, sy), major ? IM_COL32(90, 90, 100, 160) : IM_COL32(60, 60, 70, 110));
    }
}

void TopViewPanel::drawScene(const NavMeshDocument& doc, const PhysicalSpace& space, const ToolPointer& pointer) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 min = canvas_.canvasMin, max(min.x + canvas_.canvasSize.x, min.y + canvas_.canvasSize.y);
    list->PushClipRect(min, max, true);
    const RawPolygonMesh& mesh = doc.mesh();
    // Faces named by the validation, with their messages for the hover tooltip. Worked out only when the canvas is
    // painted or hovered, not every frame.
    std::vector<std::vector<const NavMeshIssue*>> faceIssues;
    const auto issuesByFace = [&]() -> const std::vector<std::vector<const NavMeshIssue*>>& {
        if (faceIssues.empty() && !mesh.faces.empty()) {
            faceIssues.resize(mesh.faces.size());
            for (const NavMeshIssue& issue : doc.report().issues)
                // A disconnected piece names a face of the main piece as its other face: only the piece is red.
                for (int f : {issue.face, issue.problem == NavMeshProblem::Disconnected ? -1 : issue.otherFace})
                    if (f >= 0 && size_t(f) < mesh.faces.size()) faceIssues[size_t(f)].push_back(&issue);
        }
        return faceIssues;
    };
    const int held = tool().heldVertex() < int(mesh.vertices.size()) ? tool().heldVertex() : -1;

    // Everything but the pointer's feedback, drawn again only when one of these changes.
    const bool moving = tool().moving() || transform_.active();
    const std::vector<int>& selectedVertices = canvas_.selectedVertices;
    const std::vector<int>& selectedFaces = canvas_.selectedFaces;
    const std::vector<int>& offFloor = canvas_.offFloorFaces();
    CanvasKey key;
    key.add(doc.revision()).add(canvas_.centre).add(canvas_.pixelsPerMetre).add(canvas_.canvasSize.x).add(canvas_.canvasSize.y);
    key.add(background_).add(overlay_).add(overlayOpacity_).add(canvas_.snap.toGrid).add(canvas_.snap.gridSize).add(held);
    key.add(space.width).add(space.depth).add(space.centre).add(space.rotationDegrees).add(moving);
    key.addAll(selectedVertices.data(), selectedVertices.size()).add(int(-1));
    key.addAll(selectedFaces.data(), selectedFaces.size()).add(int(-1));
    key.addAll(overlapFaces_.data(), overlapFaces_.size()).add(int(-1));
    key.addAll(offFloor.data(), offFloor.size()).add(canvas_.offFloorRevision());
    if (moving) key.add(pointer.screen.x).add(pointer.screen.y).add(ImGui::GetIO().KeyAlt).add(ImGui::GetIO().KeyShift);
    canvasCache_.draw(list, min, canvas_.canvasSize, key.value(), [&](ImDrawList& canvas) {
        ImDrawList* list = &canvas;
        list->AddRectFilled(min, max, IM_COL32(24, 25, 30, 255));
        if (background_) {
            // GL textures have row 0 at the bottom; the top view's -Z (image top) is at v = 1.
            list->AddImage(ImTextureID(std::uintptr_t(background_)), canvas_.toScreen(backgroundLo_), canvas_.toScreen(backgroundHi_),
                           ImVec2(0, 1), ImVec2(1, 0), IM_COL32(255, 255, 255, 150));
        }
        if (overlay_) {
            list->AddImage(ImTextureID(std::uintptr_t(overlay_)), canvas_.toScreen(overlayLo_), canvas_.toScreen(overlayHi_),
                           ImVec2(0, 0), ImVec2(1, 1), IM_COL32(255, 255, 255, int(255 * overlayOpacity_)));
        }
        drawGrid(list);
        const auto valid = [&](int v) { return v >= 0 && size_t(v) < mesh.vertices.size(); };
        // Faces are filled without anti-aliased fringes: their outlines (anti-aliased) hide the edges anyway.
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            std::vector<ImVec2> points;
            for (int v : mesh.faces[f])
                if (valid(v)) points.push_back(canvas_.toScreen(drawnVertex(doc, v)));
            if (points.size() < 3) continue;
            const bool bad = !issuesByFace()[f].empty() || canvas_.offFloor(doc, int(f));
            const bool selected = listHas(selectedFaces, int(f));
            const bool overlapping = std::binary_search(overlapFaces_.begin(), overlapFaces_.end(), int(f));
            // Concave faces are still filled (as a fan) so the user sees them; they are red anyway.
            list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
            list->AddConvexPolyFilled(points.data(), int(points.size()),
                                      selected ? selectedFill : bad ? badFill : overlapping ? overlapFill : faceFill);
            list->Flags |= ImDrawListFlags_AntiAliasedFill;
            list->AddPolyline(points.data(), int(points.size()), bad ? badEdge : faceEdge, ImDrawFlags_Closed, bad ? 2.0f : 1.0f);
        }
        // Vertices only when they are far enough apart to be told apart.
        if (canvas_.pixelsPerMetre >= 25.0)
            for (size_t v = 0; v < mesh.vertices.size(); ++v)
                list->AddCircleFilled(canvas_.toScreen(drawnVertex(doc, int(v))), 2.0f, IM_COL32(200, 210, 230, 200));
        for (int v : selectedVertices) list->AddCircleFilled(canvas_.toScreen(drawnVertex(doc, v)), 4.0f, selectedVertex);
        if (held >= 0) list->AddCircle(canvas_.toScreen(doc.vertex(held)), 7.0f, selectedVertex, 0, 2.0f);

        // The physical space P.
        const auto corners = space.corners();
        ImVec2 spacePoints[4];
        for (int i = 0; i < 4; ++i) spacePoints[i] = canvas_.toScreen(corners[size_t(i)]);
        list->AddPolyline(spacePoints, 4, spaceColour, ImDrawFlags_Closed, 2.0f);
        list->AddText(ImVec2(spacePoints[0].x + 4, spacePoints[0].y + 2), spaceColour, "P");
    });

    tool().drawPreview(doc, canvas_, pointer, list);
    transform_.drawPreview(canvas_, list);
    for (const Marker& m : markers_) {
        const ImVec2 s = canvas_.toScreen(m.position);
        list->AddCircleFilled(s, 5.0f, m.colour);
        list->AddCircle(s, 6.0f, IM_COL32(0, 0, 0, 200), 0, 1.5f);
        if (!m.label.empty()) list->AddText(ImVec2(s.x + 8, s.y - 7), m.colour, m.label.c_str());
    }
    list->PopClipRect();

    // Hover: where the cursor is, and why the face under it is invalid.
    if (pointer.hovered && !ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const int f = canvas_.pickFace(doc, pointer.world);
        ImGui::BeginTooltip();
        ImGui::Text("x %.2f  z %.2f m", pointer.world.x, pointer.world.y);
        if (f >= 0) {
            ImGui::Text("face %d", f + 1);
            for (const NavMeshIssue* issue : issuesByFace()[size_t(f)])
                ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", issue->message.c_str());
        }
        ImGui::EndTooltip();
    }
}

void TopViewPanel::draw(NavMeshDocument& doc, const PhysicalSpace& space) {
    ImGui::Begin("Top view");
    canvas_.sanitiseSelection(doc);
    drawToolbar(doc);
    canvas_.canvasMin = ImGui::GetCursorScreenPos();
    canvas_.canvasSize = ImGui::GetContentRegionAvail();
    canvas_.canvasSize.x = std::max(canvas_.canvasSize.x, 50.0f);
    canvas_.canvasSize.y = std::max(canvas_.canvasSize.y, 50.0f);
    if (!framed_) {
        glm::dvec2 lo(1e300), hi(-1e300);
        for (const glm::dvec3& v : doc.mesh().vertices) lo = glm::min(lo, glm::dvec2(v.x, v.z)), hi = glm::max(hi, glm::dvec2(v.x, v.z));
        for (const glm::dvec2& c : space.corners()) lo = glm::min(lo, c), hi = glm::max(hi, c);
        frame(lo, hi);
    }
    ImGui::InvisibleButton("canvas", canvas_.canvasSize,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    handleView();
    const ToolPointer pointer = pointerOverCanvas();
    // G / R / S own the pointer until confirmed: the chosen tool sees nothing meanwhile.
    const bool transforming = transform_.active();
    transform_.handle(doc, canvas_, pointer, tool().moving());
    handleKeys(doc, pointer);
    space_->setRoom(space);
    path_->roomShorterSide = std::min(space.width, space.depth);
    if (!transforming && !transform_.active()) tool().handle(doc, canvas_, pointer);
    // The room as the drag leaves it this frame, before the caller executes the edit.
    drawScene(doc, space_->pendingRoomEdit() ? space_->pendingRoomEdit()->space : space, pointer);
    ImGui::End();
}

}  // namespace foldvr::gui
