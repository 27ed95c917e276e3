#include "gui/editor_app.h"

#include <epoxy/gl.h>
// epoxy must come before GLFW so GLFW does not pull in the system GL header.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "foldvr/core/authoring/project_document.h"
#include "foldvr/core/fold/fold_overlaps.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_edit.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/room_fit.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/core/scene/view_defaults.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/errors.h"
#include "gui/document.h"
#include "gui/edit_journal.h"
#include "gui/file_actions.h"
#include "gui/folding_panel.h"
#include "gui/generate_popup.h"
#include "gui/layers_panel.h"
#include "gui/live_retune.h"
#include "gui/parameters_panel.h"
#include "gui/preview_panel.h"
#include "gui/scene_viewport.h"
#include "gui/shortcuts.h"
#include "gui/stage_jobs.h"
#include "gui/status_bar.h"
#include "gui/top_view_panel.h"
#include "gui/view_layers_panel.h"
#include "gui/workspace_tiles.h"

namespace foldvr::gui {
namespace {

struct OrbitCamera {
    glm::dvec3 target{0.0};
    double distance = 20.0, yawDegrees = 30.0, pitchDegrees = -35.0;

    PerspectiveCamera camera() const {
        PerspectiveCamera c;
        c.yawDegrees = yawDegrees;
        c.pitchDegrees = pitchDegrees;
        c.fovYDegrees = 60.0;
        c.eye = target - c.forward() * distance;
        return c;
    }
};

// Undo or redo the latest edit, of the mesh or of the project, in the order they were made.
void undoLast(Document& doc, TopViewPanel& topView, bool redo) {
    const auto kind = redo ? doc.journal.redo() : doc.journal.undo();
    if (!kind) return;
    if (*kind == EditJournal::Kind::Mesh) {
        redo ? doc.navmesh.redo() : doc.navmesh.undo();
        topView.clearSelection();
    } else {
        redo ? doc.projectDoc.redo() : doc.projectDoc.undo();
        doc.projectDirty = projectToJson(doc.project()) != doc.savedProjectJson;
    }
    doc.meshSteps = doc.navmesh.history().undoCount();
}

// Mesh edits made this frame enter the journal (project edits enter it as they are executed: editProject).
void recordEdits(Document& doc) {
    const size_t steps = doc.navmesh.history().undoCount();
    if (steps > doc.meshSteps) doc.journal.edited(EditJournal::Kind::Mesh);
    doc.meshSteps = steps;
}

// Undo and redo: window-wide shortcuts (the Files ones are FileActions').
void handleUndoShortcuts(Document& doc, TopViewPanel& topView) {
    const bool shift = ImGui::GetIO().KeyShift;
    if (ctrlShortcut(GLFW_KEY_Z) && !shift) undoLast(doc, topView, false);
    else if (ctrlShortcut(GLFW_KEY_Y) || (ctrlShortcut(GLFW_KEY_Z) && shift)) undoLast(doc, topView, true);
}


void handleCameraInput(OrbitCamera& orbit) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) return;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        orbit.yawDegrees -= io.MouseDelta.x * 0.3;
        orbit.pitchDegrees = std::clamp(orbit.pitchDegrees - io.MouseDelta.y * 0.3, -89.0, 89.0);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
        const PerspectiveCamera c = orbit.camera();
        const glm::dvec3 forward = c.forward();
        const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
        const glm::dvec3 up = glm::cross(right, forward);
        const double scale = orbit.distance * 0.002;
        orbit.target += (-right * double(io.MouseDelta.x) + up * double(io.MouseDelta.y)) * scale;
    }
    if (io.MouseWheel != 0.0f) orbit.distance = std::clamp(orbit.distance * std::pow(0.9, io.MouseWheel), 0.5, 5000.0);
}

// Fly with WASD (Q and E down and up, Shift 4x faster) while the pointer is over the 3D viewport: the orbit's
// target moves along the view's ground directions at 4 m/s, so orbiting afterwards turns about where one flew to.
void handleFlyKeys(OrbitCamera& orbit) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse || io.WantCaptureKeyboard) return;
    const PerspectiveCamera c = orbit.camera();
    glm::dvec3 forward = c.forward();
    forward.y = 0.0;
    if (glm::length(forward) < 1e-9) return;
    forward = glm::normalize(forward);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    glm::dvec3 move(0.0);
    if (ImGui::IsKeyDown(GLFW_KEY_W)) move += forward;
    if (ImGui::IsKeyDown(GLFW_KEY_S)) move -= forward;
    if (ImGui::IsKeyDown(GLFW_KEY_D)) move += right;
    if (ImGui::IsKeyDown(GLFW_KEY_A)) move -= right;
    if (ImGui::IsKeyDown(GLFW_KEY_E)) move.y += 1.0;
    if (ImGui::IsKeyDown(GLFW_KEY_Q)) move.y -= 1.0;
    if (move == glm::dvec3(0.0)) return;
    const double speed = 4.0 * (io.KeyShift ? 4.0 : 1.0);  // metres per second
    orbit.target += glm::normalize(move) * speed * double(io.DeltaTime);
}

// A click (no drag) in the 3D viewport picks the navigation-mesh face under the pointer: the ray through the pixel
// meets the mesh's floor plane (the mesh is flat at its floor height), and the top view selects that face.
void pickInViewport(const OrbitCamera& orbit, Document& doc, TopViewPanel& topView, ImVec2 lo, ImVec2 hi) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse || !ImGui::IsMouseReleased(ImGuiMouseButton_Left) || io.MouseDragMaxDistanceSqr[0] > 16.0f) return;
    const ImVec2 m = io.MousePos;
    if (m.x < lo.x || m.y < lo.y || m.x >= hi.x || m.y >= hi.y) return;
    const PerspectiveCamera c = orbit.camera();
    const glm::dvec3 forward = c.forward();
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double aspect = double(hi.x - lo.x) / double(hi.y - lo.y), t = std::tan(glm::radians(c.fovYDegrees) * 0.5);
    const double x = 2.0 * (m.x - lo.x) / (hi.x - lo.x) - 1.0, y = 1.0 - 2.0 * (m.y - lo.y) / (hi.y - lo.y);
    const glm::dvec3 ray = forward + right * (x * t * aspect) + up * (y * t);
    if (std::abs(ray.y) < 1e-9) return;
    const double along = (doc.navmesh.floorHeight() - c.eye.y) / ray.y;
    if (along <= 0.0) return;  // the floor is behind the camera
    const glm::dvec3 hit = c.eye + ray * along;
    topView.selectFaceAt(doc.navmesh, glm::dvec2(hit.x, hit.z), io.KeyShift);
}

// F frames the top view's selection (or the whole navigation mesh) in the 3D viewport.
void frameSelection(OrbitCamera& orbit, const Document& doc, const TopViewPanel& topView) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard || !ImGui::IsKeyPressed(GLFW_KEY_F, false)) return;
    const RawPolygonMesh& mesh = doc.navmesh.mesh();
    std::vector<int> vertices = topView.selectedVertices();
    for (int f : topView.selectedFaces()) vertices.insert(vertices.end(), mesh.faces[size_t(f)].begin(), mesh.faces[size_t(f)].end());
    if (vertices.empty())
        for (size_t v = 0; v < mesh.vertices.size(); ++v) vertices.push_back(int(v));
    if (vertices.empty()) return;
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int v : vertices) lo = glm::min(lo, mesh.vertices[size_t(v)]), hi = glm::max(hi, mesh.vertices[size_t(v)]);
    orbit.target = 0.5 * (lo + hi);
    orbit.distance = std::max(2.0, 1.2 * glm::length(hi - lo));
}

// The fold result's near overlaps for the top view (fold_overlaps.h), while the result is fresh and the mesh is as
// saved (its faces are the folding's). The status is read again at every parameter edit (every frame of a slider
// drag), the folding only when the stored one, the radius or the mesh's saved state changed.
void findNearOverlaps(Document& doc, const DerivedResults& results) {
    const bool shown = results.status(Stage::Fold) == ResultStatus::Fresh && !doc.navmesh.dirty();
    const std::string of = shown ? results.storedFingerprint(Stage::Fold) + " " + std::to_string(doc.project().render.geodesicRadius) : "";
    if (of == doc.overlapsOf) return;
    doc.overlapsOf = of;
    doc.nearOverlapFaces.clear();
    doc.overlapSummary.clear();
    if (!shown) return;
    try {
        const NavMesh saved = NavMesh::load(doc.project().navmeshPath());
        const FoldOverlaps o = measureFoldOverlaps(saved, loadFolding(results.folder(), saved).vertices, doc.project().render.geodesicRadius);
        for (const auto& [a, b] : o.near) doc.nearOverlapFaces.push_back(a), doc.nearOverlapFaces.push_back(b);
        std::sort(doc.nearOverlapFaces.begin(), doc.nearOverlapFaces.end());
        doc.nearOverlapFaces.erase(std::unique(doc.nearOverlapFaces.begin(), doc.nearOverlapFaces.end()), doc.nearOverlapFaces.end());
        char line[256];
        if (o.overlappingPairs == 0) std::snprintf(line, sizeof line, "Folding: no two quads overlap in P");
        else
            std::snprintf(line, sizeof line,
                          "Folding: R* %.2f m; %zu pairs of quads closer than %.1f m along M overlap in P (%zu quads, magenta "
                          "in the top view)",
                          o.safeRadius, o.nearOverlaps, doc.project().render.geodesicRadius, doc.nearOverlapFaces.size());
        doc.overlapSummary = line;
    } catch (const Error& e) {
        doc.overlapSummary = std::string("Folding: the near overlaps could not be read (") + e.what() + ")";
    }
}

void drawSidePanel(Document* doc, LogContext& log, TopViewPanel& topView, GeneratePopup& generate, StageJobs& jobs,
                   const WorkspaceRect& tile) {
    placeNextWindow(tile);
    ImGui::Begin("Project");
    if (!doc) {
        ImGui::TextWrapped("No project: File > New (Ctrl+N) or Open (Ctrl+O).");
    } else {
        const SceneStatistics& s = doc->statistics;
        ImGui::Text("%s%s", doc->name().c_str(), doc->dirty() ? " *" : "");
        ImGui::SameLine();
        if (ImGui::SmallButton("Save")) saveDocument(*doc, log);
        ImGui::Separator();
        ImGui::Text("Scene: %s", doc->project().scene.c_str());
        ImGui::Text("  %zu triangles, %zu materials", s.triangles, s.materials);
        ImGui::Text("  textured %.0f %%, area %.0f m^2", s.texturedFraction * 100.0, s.surfaceArea);
        const RawPolygonMesh& mesh = doc->navmesh.mesh();
        ImGui::Text("Navigation mesh: %s", doc->project().navmesh.c_str());
        ImGui::Text("  %zu quads, %zu vertices", mesh.faces.size(), mesh.vertices.size());
        ImGui::TextWrapped("  %s", doc->navmesh.report().summary().c_str());
        const auto stepName = [&](std::optional<EditJournal::Kind> kind, bool redo) {
            if (!kind) return std::string();
            if (*kind == EditJournal::Kind::Mesh) return redo ? doc->navmesh.history().redoName() : doc->navmesh.history().undoName();
            return redo ? doc->projectDoc.redoName() : doc->projectDoc.undoName();
        };
        const auto nextUndo = doc->journal.nextUndo(), nextRedo = doc->journal.nextRedo();
        ImGui::BeginDisabled(!nextUndo);
        if (ImGui::Button("Undo")) undoLast(*doc, topView, false);
        ImGui::EndDisabled();
        if (nextUndo && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("%s (Ctrl+Z)", stepName(nextUndo, false).c_str());
        ImGui::SameLine();
        ImGui::BeginDisabled(!nextRedo);
        if (ImGui::Button("Redo")) undoLast(*doc, topView, true);
        ImGui::EndDisabled();
        if (nextRedo && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("%s (Ctrl+Y, Ctrl+Shift+Z)", stepName(nextRedo, true).c_str());
        generate.draw(doc->scene, doc->project().scene, std::min(doc->project().space.width, doc->project().space.depth), doc->navmesh);
        ImGui::Text("Physical space: %.1f x %.1f m", doc->project().space.width, doc->project().space.depth);
        if (const std::string json = projectToJson(doc->project()); json != doc->statusOfJson || doc->roomFitRevision != doc->navmesh.revision()) {
            doc->statusOfJson = json;
            doc->roomFitRevision = doc->navmesh.revision();
            const RoomFit fit = estimateRoomFit(mesh, doc->project().space, doc->project().evaluation);
            doc->roomFit = describeRoomFit(fit, doc->project().evaluation) + "; folding: " + toString(projectFoldMethod(doc->project().fold));
            doc->resultStatus.clear();
            const DerivedResults results(doc->project());
            for (const Stage stage : {Stage::Bake, Stage::Fold}) {
                const ResultStatus status = results.status(stage);
                doc->resultStatus += std::string(doc->resultStatus.empty() ? "" : ", ") + stageName(stage) + " " +
                                     (status == ResultStatus::Fresh ? "fresh" : status == ResultStatus::Stale ? "stale" : "missing");
            }
            findNearOverlaps(*doc, results);
        }
        ImGui::TextWrapped("Room fit: %s", doc->roomFit.c_str());
        ImGui::TextWrapped("Results: %s", doc->resultStatus.c_str());
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("stale: an input or parameter changed since the result was made (the navigation mesh as saved)");
        if (!doc->overlapSummary.empty()) {
            if (!doc->nearOverlapFaces.empty()) ImGui::Checkbox("##near overlaps", &doc->showOverlaps), ImGui::SameLine();
            ImGui::TextWrapped("%s", doc->overlapSummary.c_str());
        }
        ImGui::SameLine();
        jobs.drawControls(doc->project(), doc->dirty());
        drawLiveRetune(*doc, log, jobs.running());
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Log");
    ImGui::BeginChild("log", ImVec2(0, 0), true);
    for (const std::string& line : log.lines) ImGui::TextWrapped("%s", line.c_str());
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);  // follow new lines
    ImGui::EndChild();
    ImGui::End();
}

std::string windowTitle(const Document* doc) {
    return doc ? "FoldVR - " + doc->name() + (doc->dirty() ? " *" : "") : "FoldVR";
}

// Median, 95th percentile and worst of frame times (milliseconds), with the frame count.
void printFrameTimes(const char* what, std::vector<double> ms) {
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    const auto at = [&](double q) { return ms[std::min(ms.size() - 1, size_t(q * double(ms.size() - 1) + 0.5))]; };
    std::printf("frame times %s: %zu frames, median %.1f ms (%.0f fps), 95th percentile %.1f ms, worst %.1f ms\n", what,
                ms.size(), at(0.5), 1000.0 / std::max(1e-9, at(0.5)), at(0.95), ms.back());
}

// --frame-stats: each frame's time, by what the editor did meanwhile.
class FrameTimes {
public:
    void record(int frame, bool cameraMoved, bool jobRunning) {
        const double now = glfwGetTime();
        if (frame > 0) (cameraMoved ? moving_ : jobRunning ? job_ : idle_).push_back(1000.0 * (now - last_));
        last_ = now;
    }
    void print() const {
        printFrameTimes("while idle", idle_);
        printFrameTimes("while a job ran", job_);
        printFrameTimes("while the 3D camera moved", moving_);
    }

private:
    std::vector<double> idle_, job_, moving_;
    double last_ = glfwGetTime();
};

// 60 frames a second within a second of the user's last input, 30 otherwise: between frames the thread sleeps in
// glfwWaitEventsTimeout, which input ends at once, so the cores go to the jobs. Unpaced (a --frames N screenshot),
// frames are drawn back to back.
class FramePacer {
public:
    explicit FramePacer(bool paced) : paced_(paced) {}
    // Waits for the next frame's time (or an event) and returns how long the previous frame took, in seconds.
    double wait() {
        const double now = glfwGetTime(), period = now - lastInput_ < 1.0 ? 1.0 / 60.0 : 1.0 / 30.0;
        const double left = frameStart_ + period - now;
        if (paced_ && left > 0.0) {
            glfwWaitEventsTimeout(std::max(0.0, left));
            if (glfwGetTime() < frameStart_ + period - 1e-3) lastInput_ = glfwGetTime();  // woken by an event
        } else {
            glfwPollEvents();
        }
        const double previous = glfwGetTime() - frameStart_;
        frameStart_ = glfwGetTime();
        return previous;
    }

private:
    bool paced_;
    double lastInput_ = glfwGetTime(), frameStart_ = glfwGetTime();
};

void saveWindow(const std::string& path, int width, int height) {
    ImageRGBA8 image(width, height);
    std::vector<std::uint8_t> rows(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    for (int y = 0; y < height; ++y) std::memcpy(image.at(0, y), &rows[size_t(height - 1 - y) * width * 4], size_t(width) * 4);
    writePng(path, image);
}

// F12 (save the screenshot and quit with --frames 0), latched by a GLFW key callback that ImGui chains to: ImGui
// 1.86 keeps key state only, so a tap that begins and ends between two frames (xdotool key F12) would be lost.
bool f12Pressed = false;
void latchF12(GLFWwindow*, int key, int, int action, int) {
    if (key == GLFW_KEY_F12 && action == GLFW_PRESS) f12Pressed = true;
}

}  // namespace

// What belongs to the open document's views: made afresh when another project opens.
struct Workspace {
    explicit Workspace(LogContext& log)
        : topView(warnInto(log)), generate(warnInto(log)), folding(warnInto(log)), layers(warnInto(log)), viewLayers(log), preview(log) {}
    static std::function<void(const std::string&)> warnInto(LogContext& log) {
        return [&log](const std::string& message) { log.log(LogLevel::Warning, message); };
    }
    OrbitCamera orbit;
    TopViewPanel topView;
    GeneratePopup generate;
    FoldingPanel folding;
    LayersPanel layers;
    ViewLayersPanel viewLayers;
    PreviewPanel preview;
    SceneViewport viewport;
    DockPanel dockShown = DockPanel::Folding;
};

// The orbit camera over the navigation mesh, the top view over the floor plan.
void frameDocument(Workspace& w, Document& doc) {
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec3& v : doc.navmesh.mesh().vertices)
        lo = glm::min(lo, glm::dvec2(v.x, v.z)), hi = glm::max(hi, glm::dvec2(v.x, v.z));
    if (lo.x <= hi.x) {
        const glm::dvec2 c = (lo + hi) * 0.5;
        w.orbit.target = glm::dvec3(c.x, doc.navmesh.floorHeight(), c.y);
        w.orbit.distance = std::max(2.0, std::max(hi.x - lo.x, hi.y - lo.y) * 1.2);
    }
    if (doc.topView) w.topView.setBackground(doc.topView->colourTexture(), doc.topLo, doc.topHi);
}

// The windows of the open project on their tiles: Parameters, Top view and Layers, the dock's panel; then the frame's
// edits enter the journal and the autosave runs when due. Returns whether the dock's tabs changed the splits.
bool drawDocumentWindows(Document& doc, Workspace& w, const WorkspaceTiles& tiles, WorkspaceSplits& splits,
                         ParametersPanel& parameters, const SceneRenderer& renderer, LogContext& log, double autosaveSeconds) {
    handleUndoShortcuts(doc, w.topView);
    placeNextWindow(tiles.parameters);
    bool saveRequested = false;
    if (std::optional<ProjectEditRequest> edit = parameters.draw(doc.project(), saveRequested)) editProject(doc, std::move(*edit));
    if (saveRequested) saveDocument(doc, log);
    if (tiles.rightColumnShown) {
        // The Layers window needs the scene's top view; without it the Top view takes the whole column.
        WorkspaceRect topTile = tiles.topView;
        if (!doc.topView) topTile.height = tiles.layers.bottom() - topTile.y;
        placeNextWindow(topTile);
        std::vector<TopViewPanel::Marker> markers;
        if (const PreviewPose* pose = w.preview.pose()) markers.push_back({pose->virtualPosition, IM_COL32(255, 80, 60, 255), "user"});
        if (const glm::dvec3* v = w.viewLayers.viewpoint()) markers.push_back({{v->x, v->z}, IM_COL32(255, 210, 60, 255), "viewpoint"});
        w.topView.setMarkers(std::move(markers));
        w.topView.setOverlapFaces(doc.showOverlaps ? doc.nearOverlapFaces : std::vector<int>{});
        w.topView.setFloorCheck(floorCheckOver(doc.scene));
        w.topView.draw(doc.navmesh, doc.project().space);
        if (std::optional<TopViewPanel::RoomEdit> room = w.topView.takeRoomEdit())
            editProject(doc, {setRoom(doc.project(), room->space), room->continuesLast});
        if (doc.topView) {
            placeNextWindow(tiles.layers);
            w.layers.draw(doc.project(), doc.scene, doc.topCamera, w.topView);
        }
    }
    const bool splitsChanged = drawDockTabs(tiles.dockTabs, w.dockShown, splits);
    placeNextWindow(tiles.dock);
    switch (w.dockShown) {
        case DockPanel::Folding: w.folding.draw(doc.navmesh.mesh(), doc.navmesh.report().ok(), doc.project()); break;
        case DockPanel::Preview: w.preview.draw(doc.project(), doc.dirty()); break;
        case DockPanel::ViewLayers:
            w.viewLayers.draw(doc.project(), doc.scene, *doc.gpu, doc.navmesh.mesh(), doc.navmesh.report().ok(), renderer);
            break;
    }
    recordEdits(doc);
    autosaveIfDue(doc, log, autosaveSeconds);
    return splitsChanged;
}

// The 3D viewport on its tile, behind every window: the scene (drawn again only when the view changed,
// SceneViewport) or the baked layer on the model. `width` x `height`: the framebuffer.
void drawSceneBehindWindows(const Document& doc, Workspace& drawn, const WorkspaceTiles& tiles, const SceneRenderer& renderer,
                            int width, int height, bool cameraMoving, double previousFrameSeconds) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const WorkspaceRect& view3d = tiles.viewport;
    const float scale = display.x > 0 ? float(width) / display.x : 1.0f;
    const int x0 = int(view3d.x * scale), x1 = int(view3d.right() * scale);
    const int y0 = int((display.y - view3d.bottom()) * scale), y1 = int((display.y - view3d.y) * scale);
    const ViewTransform view = drawn.orbit.camera().transform(double(std::max(1, x1 - x0)) / std::max(1, y1 - y0));
    const ImVec2 lo(view3d.x, view3d.y), hi(view3d.right(), view3d.bottom());
    if (!tiles.viewportShown || x1 - x0 <= 16 || y1 - y0 <= 16) return;
    if (!drawn.layers.drawsModel()) {
        drawn.viewport.render(renderer, *doc.gpu, view, x1 - x0, y1 - y0, cameraMoving, previousFrameSeconds);
        glViewport(0, 0, width, height);
        ImGui::GetBackgroundDrawList()->AddImage(ImTextureID(std::uintptr_t(drawn.viewport.texture())), lo, hi, ImVec2(0, 1),
                                                 ImVec2(1, 0));
    } else {
        // The baked layer on the model, rendered again only when the view changed.
        const int divisor = cameraMoving ? SceneViewport::kMovingDivisor : 1;
        const ImageTexture& model = drawn.layers.model(view, (x1 - x0) / divisor, (y1 - y0) / divisor);
        ImGui::GetBackgroundDrawList()->AddImage(model.id(), lo, hi);
    }
}

// The main window with its OpenGL 4.5 core context current; throws Error when there is no display or no such GL.
GLFWwindow* openEditorWindow(const EditorOptions& options) {
    if (!glfwInit()) throw Error("cannot open a window: GLFW failed to initialise (is DISPLAY set? run under Xvfb for headless use)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "FoldVR", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw Error("cannot open an OpenGL 4.5 core window");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    return window;
}

// Dear ImGui on the window, with F12 latched for scripted screenshots.
void startImGui(GLFWwindow* window) {
    GlContext::requireGl45();
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder
    f12Pressed = false;
    glfwSetKeyCallback(window, latchF12);  // before ImGui installs its callbacks, which call this one first
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450");
}

int runEditorApp(const EditorOptions& options) {
    GLFWwindow* window = openEditorWindow(options);
    int exitCode = 0;
    {
        startImGui(window);

        LogContext log;
        log.log(LogLevel::Info, "OpenGL: " + GlContext::describeCurrent());
        const SceneRenderer renderer;
        std::unique_ptr<Document> doc;
        auto workspace = std::make_unique<Workspace>(log);
        ParametersPanel parameters;
        StageJobs jobs([&log](const std::string& message) { log.log(LogLevel::Info, message); });
        StatusBar statusBar;
        FileActions files(log, renderer, [&](Document& opened) {
            workspace = std::make_unique<Workspace>(log);
            frameDocument(*workspace, opened);
        });
        if (!options.projectPath.empty()) files.openNow(options.projectPath, doc);
        // The workspace's splits, as the designer left them (workspace_layout.h); saved when a drag or the enlarge
        // toggle changes them, never otherwise (a session that changed nothing writes nothing).
        const std::string splitsPath = defaultWorkspaceStorePath();
        std::string splitsProblem;
        WorkspaceSplits splits = loadWorkspaceSplits(splitsPath, splitsProblem);
        if (!splitsProblem.empty()) log.log(LogLevel::Warning, splitsProblem);
        const auto saveSplits = [&] {
            if (const std::string problem = saveWorkspaceSplits(splitsPath, splits); !problem.empty()) log.log(LogLevel::Warning, problem);
        };
        std::string title;
        FrameTimes frameTimes;  // --frame-stats
        bool lastFrameMoved = false;

        FramePacer pacer(options.screenshotPath.empty() || options.frames == 0);
        for (int frame = 0;; ++frame) {
            const double previousFrameSeconds = pacer.wait();
            if (options.frameStatistics) frameTimes.record(frame, lastFrameMoved, jobs.running());
            if (glfwWindowShouldClose(window)) {
                glfwSetWindowShouldClose(window, GLFW_FALSE);  // the prompt decides
                files.requestQuit(doc.get());
            }
            if (files.quitConfirmed()) break;
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            Workspace& w = *workspace;  // this frame's; a file action below may replace it for the next one
            const ImVec2 display = ImGui::GetIO().DisplaySize;
            float menuHeight = 0.0f;
            if (ImGui::BeginMainMenuBar()) {
                menuHeight = ImGui::GetWindowSize().y;
                if (ImGui::BeginMenu("File")) {
                    files.drawMenuItems(doc.get(), jobs.running());
                    ImGui::EndMenu();
                }
                if (ImGui::BeginMenu("Edit")) {
                    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, doc && doc->journal.nextUndo())) undoLast(*doc, w.topView, false);
                    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, doc && doc->journal.nextRedo())) undoLast(*doc, w.topView, true);
                    ImGui::EndMenu();
                }
                ImGui::EndMainMenuBar();
            }
            // The tiled workspace (docs/editor.md "Workspace"): every window on its tile, resized by the splitters.
            const float areaHeight = display.y - menuHeight - StatusBar::height;
            const WorkspaceTiles tiles = layOutWorkspace(display.x, display.y, menuHeight, StatusBar::height, splits);
            const WorkspaceRect& view3d = tiles.viewport;
            const OrbitCamera before = w.orbit;
            if (tiles.viewportShown) {
                handleCameraInput(w.orbit);
                handleFlyKeys(w.orbit);
            }
            files.handleShortcuts(doc.get(), jobs.running());
            if (doc && tiles.viewportShown) {
                frameSelection(w.orbit, *doc, w.topView);
                pickInViewport(w.orbit, *doc, w.topView, ImVec2(view3d.x, view3d.y), ImVec2(view3d.right(), view3d.bottom()));
            }
            const bool cameraMoving = before.target != w.orbit.target || before.distance != w.orbit.distance ||
                                      before.yawDegrees != w.orbit.yawDegrees || before.pitchDegrees != w.orbit.pitchDegrees;
            lastFrameMoved = cameraMoving;
            drawSidePanel(doc.get(), log, w.topView, w.generate, jobs, tiles.project);
            if (jobs.poll() && doc) {
                doc->statusOfJson.clear();  // the results on disk changed
                w.layers.reload();
            }
            if (doc && updateLiveRetune(*doc, log, ImGui::GetTime(), jobs.running())) {
                doc->statusOfJson.clear();  // the live retune wrote new results
                w.layers.reload();
            }
            if (doc && drawDocumentWindows(*doc, w, tiles, splits, parameters, renderer, log, options.autosaveSeconds)) saveSplits();
            if (drawSplitters(tiles, splits, display.x, areaHeight)) saveSplits();
            files.drawPopups(doc);
            statusBar.draw({doc ? doc->name() : "", doc && doc->dirty(), jobs.label(), jobs.progress(),
                            log.lines.empty() ? "" : log.lines.back()});
            // The 3D viewport fills its tile, behind every window (a file action above may have made a new workspace).
            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            if (doc) drawSceneBehindWindows(*doc, *workspace, tiles, renderer, width, height, cameraMoving, previousFrameSeconds);
            ImGui::Render();
            if (windowTitle(doc.get()) != title) {
                title = windowTitle(doc.get());
                glfwSetWindowTitle(window, title.c_str());
            }

            glViewport(0, 0, width, height);
            glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            const bool shotNow = options.frames > 0 ? frame + 1 >= options.frames : f12Pressed;
            if (!options.screenshotPath.empty() && shotNow) {
                saveWindow(options.screenshotPath, width, height);
                break;
            }
            glfwSwapBuffers(window);
        }
        if (options.frameStatistics) frameTimes.print();
        jobs.cancel();
        workspace.reset();
        doc.reset();  // GL objects go while the context is still current
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return exitCode;
}

}  // namespace foldvr::gui
