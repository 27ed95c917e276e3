#pragma once
// The editor's Files (docs/editor.md): New, Open, Open Recent, Save, Save As and Quit, from the File menu and with
// their shortcuts (Ctrl+N, Ctrl+O, Ctrl+S, Ctrl+Shift+S, Ctrl+Q); a prompt (Save / Discard / Cancel) before anything
// replaces or closes a project with unsaved changes; the autosave every kAutosaveSeconds and the offer to recover
// from it when a project opens. Errors (a bad file, a failed save) go to the log; the editor stays open.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "foldvr/core/authoring/autosave.h"
#include "foldvr/core/authoring/recent_projects.h"
#include "foldvr/core/project/physical_space.h"
#include "gui/document.h"
#include "gui/path_dialog.h"

namespace foldvr::gui {

class FileActions {
public:
    // `opened` runs after a document replaced the previous one (the editor resets its views).
    FileActions(LogContext& log, const SceneRenderer& renderer, std::function<void(Document&)> opened);

    // The File menu's items, inside an open menu bar. `busy`: a job runs, so nothing may replace the project.
    void drawMenuItems(Document* doc, bool busy);
    void handleShortcuts(Document* doc, bool busy);
    // The dialogs and prompts; may replace `doc`. Call once per frame.
    void drawPopups(std::unique_ptr<Document>& doc);
    // Opens `path` at once (the command line), offering recovery when it has an autosave.
    void openNow(const std::string& path, std::unique_ptr<Document>& doc);
    // The window's close button or Quit: asks first when there are unsaved changes.
    void requestQuit(const Document* doc);
    bool quitConfirmed() const { return quit_; }
    const RecentProjects& recent() const { return recent_; }

private:
    enum class Action { None, New, Open, OpenPath, Quit };
    void request(Action action, const Document* doc, const std::string& path = "");
    void proceed(std::unique_ptr<Document>& doc);
    void replace(std::unique_ptr<Document>& doc, std::unique_ptr<Document> next);
    void drawNewProject(std::unique_ptr<Document>& doc);
    void drawUnsavedPrompt(std::unique_ptr<Document>& doc);
    void drawRecoveryPrompt(std::unique_ptr<Document>& doc);

    LogContext& log_;
    const SceneRenderer& renderer_;
    std::function<void(Document&)> opened_;
    RecentProjects recent_;
    PathDialog openDialog_, saveAsDialog_;
    Action pending_ = Action::None;  // waiting for the unsaved-changes prompt
    std::string pendingPath_;
    bool promptUnsaved_ = false, quit_ = false, saveAsRequested_ = false;
    // New project: the fields of its popup.
    bool newRequested_ = false;
    char newProject_[1024] = {}, newScene_[1024] = {}, newNavmesh_[1024] = {};
    double newWidth_ = 4.0, newDepth_ = 4.0;
    std::string newProblem_;
    std::optional<RecoveredEdits> recovery_;
    bool promptRecovery_ = false;
};

}  // namespace foldvr::gui
