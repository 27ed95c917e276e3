// New, Open, Save As, Quit, the unsaved-changes prompt and recovery (file_actions.h).
#include "gui/file_actions.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstring>
#include <filesystem>

#include "foldvr/runtime/errors.h"
#include "gui/shortcuts.h"

namespace foldvr::gui {
namespace {

namespace fs = std::filesystem;

bool ctrlPressed(int glfwKey, bool shift) { return ctrlShortcut(glfwKey) && ImGui::GetIO().KeyShift == shift; }

std::string folderOf(const Document* doc) {
    return doc ? fs::path(doc->project().file).parent_path().string() : fs::current_path().string();
}

}  // namespace

FileActions::FileActions(LogContext& log, const SceneRenderer& renderer, std::function<void(Document&)> opened)
    : log_(log), renderer_(renderer), opened_(std::move(opened)), recent_(RecentProjects::defaultStorePath()) {
    if (!recent_.problem().empty()) log_.log(LogLevel::Warning, recent_.problem());
}

void FileActions::drawMenuItems(Document* doc, bool busy) {
    const char* busyWhy = "a job is running: cancel it or let it finish first";
    if (ImGui::MenuItem("New...", "Ctrl+N", false, !busy)) request(Action::New, doc);
    if (ImGui::MenuItem("Open...", "Ctrl+O", false, !busy)) request(Action::Open, doc);
    if (ImGui::BeginMenu("Open Recent", !busy && !recent_.paths().empty())) {
        for (const std::string& path : recent_.paths())
            if (ImGui::MenuItem(path.c_str())) request(Action::OpenPath, doc, path);
        ImGui::EndMenu();
    }
    if (busy && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", busyWhy);
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S", false, doc != nullptr)) saveDocument(*doc, log_);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S", false, doc != nullptr)) saveAsRequested_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(doc);
}

void FileActions::handleShortcuts(Document* doc, bool busy) {
    if (!busy && ctrlPressed(GLFW_KEY_N, false)) request(Action::New, doc);
    if (!busy && ctrlPressed(GLFW_KEY_O, false)) request(Action::Open, doc);
    if (doc && ctrlPressed(GLFW_KEY_S, false)) saveDocument(*doc, log_);
    if (doc && ctrlPressed(GLFW_KEY_S, true)) saveAsRequested_ = true;
    if (ctrlPressed(GLFW_KEY_Q, false)) requestQuit(doc);
}

void FileActions::requestQuit(const Document* doc) { request(Action::Quit, doc); }

void FileActions::request(Action action, const Document* doc, const std::string& path) {
    pending_ = action;
    pendingPath_ = path;
    promptUnsaved_ = doc && doc->dirty();  // else drawPopups proceeds at once
}

void FileActions::replace(std::unique_ptr<Document>& doc, std::unique_ptr<Document> next) {
    // Still dirty here means the designer chose Discard: the side file must not offer those edits again.
    if (doc && doc->dirty()) discardAutosave(doc->project().file);
    // The views first: their jobs may read the old document, which must outlive them.
    opened_(*next);
    doc = std::move(next);
    recent_.add(doc->project().file);
}

void FileActions::openNow(const std::string& path, std::unique_ptr<Document>& doc) {
    try {
        std::unique_ptr<Document> next = openDocument(path, log_, renderer_);
        replace(doc, std::move(next));
    } catch (const Error& e) {
        log_.log(LogLevel::Error, e.what());  // the editor stays, with the previous project if there was one
        return;
    }
    try {
        recovery_ = readAutosave(doc->project().file);
        promptRecovery_ = recovery_.has_value();
    } catch (const Error& e) {
        log_.log(LogLevel::Warning, std::string(e.what()) + " (left in place; delete it to silence this)");
    }
}

void FileActions::proceed(std::unique_ptr<Document>& doc) {
    const Action action = pending_;
    pending_ = Action::None;
    switch (action) {
    case Action::New:
        newRequested_ = true;
        std::strncpy(newProject_, (fs::path(folderOf(doc.get())) / "untitled.foldvr").string().c_str(), sizeof newProject_ - 1);
        if (doc) std::strncpy(newScene_, doc->project().scenePath().c_str(), sizeof newScene_ - 1);
        newProblem_.clear();
        break;
    case Action::Open:
        openDialog_.open("Open project", folderOf(doc.get()), ".foldvr", true);
        break;
    case Action::OpenPath:
        openNow(pendingPath_, doc);
        break;
    case Action::Quit:
        if (doc && doc->dirty()) discardAutosave(doc->project().file);
        quit_ = true;
        break;
    case Action::None:
        break;
    }
}

void FileActions::drawUnsavedPrompt(std::unique_ptr<Document>& doc) {
    if (promptUnsaved_) {
        ImGui::OpenPopup("Unsaved changes");
        promptUnsaved_ = false;
    }
    if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("%s has unsaved changes.", doc ? doc->name().c_str() : "The project");
    ImGui::TextDisabled("Save them first, discard them, or go back to the project.");
    if (ImGui::Button("Save", ImVec2(90, 0))) {
        ImGui::CloseCurrentPopup();
        if (doc && saveDocument(*doc, log_)) proceed(doc);
        else pending_ = Action::None;  // the save failed (the log says why): nothing is lost
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(90, 0))) {
        ImGui::CloseCurrentPopup();
        proceed(doc);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        ImGui::CloseCurrentPopup();
        pending_ = Action::None;
    }
    ImGui::EndPopup();
}

void FileActions::drawRecoveryPrompt(std::unique_ptr<Document>& doc) {
    if (promptRecovery_) {
        ImGui::OpenPopup("Recover unsaved edits?");
        promptRecovery_ = false;
    }
    if (!ImGui::BeginPopupModal("Recover unsaved edits?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    if (!doc || !recovery_) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    ImGui::Text("An autosave of %s from %s holds edits that were never saved:", doc->name().c_str(), recovery_->savedAt.c_str());
    ImGui::Text("the last session ended without saving or discarding them.");
    ImGui::TextDisabled("%s%s", recovery_->navmesh ? "the navigation mesh and " : "", "the project's parameters");
    ImGui::TextDisabled("Enter recovers them.");
    if (ImGui::Button("Recover", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false)) {
        applyRecoveredEdits(*doc, *recovery_);
        log_.log(LogLevel::Info, "recovered the edits autosaved at " + recovery_->savedAt + " (unsaved; Ctrl+Z undoes them)");
        recovery_.reset();
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard them", ImVec2(110, 0))) {
        discardAutosave(doc->project().file);
        log_.log(LogLevel::Info, "discarded the autosaved edits");
        recovery_.reset();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void FileActions::drawNewProject(std::unique_ptr<Document>& doc) {
    if (newRequested_) {
        ImGui::OpenPopup("New project");
        newRequested_ = false;
    }
    ImGui::SetNextWindowSize(ImVec2(600, 0), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal("New project", nullptr)) return;
    ImGui::SetNextItemWidth(-170);
    ImGui::InputText("project file", newProject_, sizeof newProject_);
    ImGui::SetNextItemWidth(-170);
    ImGui::InputText("scene (glTF)", newScene_, sizeof newScene_);
    ImGui::SetNextItemWidth(-170);
    ImGui::InputText("navigation mesh (OBJ)", newNavmesh_, sizeof newNavmesh_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("empty: generated from the scene's walkable floor, beside the project");
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble("physical width (m)", &newWidth_, 0.5, 1.0, "%.2f");
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble("physical depth (m)", &newDepth_, 0.5, 1.0, "%.2f");
    if (!newProblem_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", newProblem_.c_str());
    if (ImGui::Button("Create", ImVec2(90, 0))) {
        try {
            if (!(newWidth_ >= 0.5 && newDepth_ >= 0.5)) throw InputError("physical space", "each side must be at least 0.5 m");
            PhysicalSpace space;
            space.width = newWidth_;
            space.depth = newDepth_;
            RecordingContext quiet;
            const Project created = newNavmesh_[0] ? createProject(newProject_, newScene_, newNavmesh_, space, false, quiet)
                                                   : createProjectWithGeneratedNavMesh(newProject_, newScene_, space, false, quiet);
            if (!quiet.infos.empty()) log_.log(LogLevel::Info, quiet.infos);
            ImGui::CloseCurrentPopup();
            openNow(created.file, doc);
        } catch (const Error& e) {
            newProblem_ = e.what();  // the popup stays, with the reason: nothing was written
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(90, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void FileActions::drawPopups(std::unique_ptr<Document>& doc) {
    if (pending_ != Action::None && !promptUnsaved_ && !ImGui::IsPopupOpen("Unsaved changes")) proceed(doc);
    drawUnsavedPrompt(doc);
    if (saveAsRequested_ && doc) {
        saveAsDialog_.open("Save project as", doc->project().file, ".foldvr", false);
        saveAsRequested_ = false;
    }
    if (const auto path = saveAsDialog_.draw(); path && doc) {
        if (saveDocument(*doc, log_, *path)) recent_.add(doc->project().file);  // the title follows doc->name()
    }
    if (const auto path = openDialog_.draw()) openNow(*path, doc);
    drawNewProject(doc);
    drawRecoveryPrompt(doc);
}

}  // namespace foldvr::gui
