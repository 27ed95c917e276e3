#pragma once
// The project open in the editor: the project and its scene, the navigation mesh being edited with its undo
// journal, and the GPU copies the viewports draw; opening, saving (Save and Save As) and the autosave of unsaved
// edits (autosave.h) go through the core API the subcommands use.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "foldvr/core/authoring/autosave.h"
#include "foldvr/core/authoring/project_document.h"
#include "foldvr/core/authoring/tune_loop.h"
#include "foldvr/core/navmesh/navmesh_edit.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/render/scene_renderer.h"
#include "gui/edit_journal.h"

namespace foldvr::gui {

// Feeds the log panel.
class LogContext : public Context {
public:
    void log(LogLevel level, const std::string& message) override {
        lines.push_back((level == LogLevel::Warning ? "warning: " : level == LogLevel::Error ? "error: " : "") + message);
    }
    std::vector<std::string> lines;
};

// A change of the project a panel asks for: the command, and whether it continues the panel's last one (the same
// widget or drag still held: then it is absorbed into that step).
struct ProjectEditRequest {
    std::unique_ptr<ProjectCommand> command;
    bool continuesLast = false;
};

struct Document {
    ProjectDocument projectDoc;  // the project with its undo history; panels change it through commands only
    const Project& project() const { return projectDoc.project(); }
    Scene scene;
    NavMeshDocument navmesh;  // the mesh being edited, with its undo history and live validation
    std::unique_ptr<SceneGpu> gpu;
    SceneStatistics statistics;
    // The scene seen from above, rendered once for the top view's background, and the rectangle it covers.
    std::unique_ptr<RenderTarget> topView;
    glm::dvec2 topLo{0.0}, topHi{0.0};
    TopViewCamera topCamera;
    std::string savedProjectJson;  // the project as last loaded or saved: dirty when it differs
    bool projectDirty = false;
    // The journal orders mesh and project steps for Ctrl+Z.
    EditJournal journal;
    size_t meshSteps = 0;  // the mesh history's length the journal knows of
    // The status of each derived result for the project as edited (unsaved parameter changes included), worked out
    // again only when the project changes: it reads the stamp files.
    std::string statusOfJson;
    long long roomFitRevision = -1;  // navmesh revision the room fit line was computed for
    std::string roomFit;
    std::string resultStatus;
    // The stored folding's near overlaps (quads of M closer than the draw radius along M whose images overlap in P),
    // shown in the top view while the fold result is fresh and the mesh unedited; with their summary line.
    std::vector<int> nearOverlapFaces;
    std::string overlapSummary;
    std::string overlapsOf;  // the stored folding, radius and mesh state they were found for (read again only when it changes)
    bool showOverlaps = true;
    // Autosave: when the edits were last written to the side file (or the document became dirty).
    std::chrono::steady_clock::time_point lastAutosave = std::chrono::steady_clock::now();

    // The live retune's loop while "Live retune" is ticked (live_retune.h).
    std::unique_ptr<TuneLoop> liveRetune;

    bool dirty() const { return projectDirty || navmesh.dirty(); }
    std::string name() const;
};

// Loads the project, its scene and mesh, and uploads the scene; throws Error (the caller logs it, the editor stays).
std::unique_ptr<Document> openDocument(const std::string& path, LogContext& log, const SceneRenderer& renderer);

// Saves the project (atomically) and the navigation mesh when it changed, then drops the autosave. With `asPath`,
// Save As: the project goes to that file with its own copy of the mesh beside it (navmeshPathBeside), so the
// original project and its mesh stay as they were. Errors go to the log; returns whether it saved.
bool saveDocument(Document& doc, LogContext& log, const std::string& asPath = "");

// Writes the autosave side file when the document has had unsaved edits for `intervalSeconds` (kAutosaveSeconds
// unless a scripted session asks for less).
void autosaveIfDue(Document& doc, LogContext& log, double intervalSeconds);

// Executes a panel's change of the project (a new step in the journal unless it continues the last one).
void editProject(Document& doc, ProjectEditRequest request);

// Applies recovered edits as one undoable step each (mesh, project): the document is then dirty.
void applyRecoveredEdits(Document& doc, const RecoveredEdits& edits);

}  // namespace foldvr::gui
