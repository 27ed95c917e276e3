// The open project (document.h).
#include "gui/document.h"

#include <filesystem>

#include "foldvr/core/authoring/autosave.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/view_defaults.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::gui {

std::string Document::name() const { return std::filesystem::path(project().file).filename().string(); }

std::unique_ptr<Document> openDocument(const std::string& path, LogContext& log, const SceneRenderer& renderer) {
    auto doc = std::make_unique<Document>();
    doc->projectDoc = ProjectDocument(loadProject(path));
    doc->savedProjectJson = projectToJson(doc->project());
    doc->scene = loadGltf(doc->project().scenePath(), log);
    doc->navmesh = NavMeshDocument::load(doc->project().navmeshPath());
    doc->statistics = doc->scene.statistics();
    doc->gpu = std::make_unique<SceneGpu>(doc->scene);
    if (!doc->navmesh.report().ok()) {
        log.log(LogLevel::Warning, "navigation mesh: " + doc->navmesh.report().summary());
    } else {
        // The floor plan under the top view, framed as the CLI's top views are (ceilings cut away).
        const TopViewCamera top = defaultTopView(NavMesh::fromRaw(doc->navmesh.mesh(), doc->project().navmesh),
                                                 doc->statistics.bounds, 1.0);
        doc->topView = std::make_unique<RenderTarget>(1024, 1024);
        renderer.render(*doc->gpu, top.transform(), *doc->topView);
        doc->topCamera = top;
        doc->topLo = top.centre - top.size * 0.5;
        doc->topHi = top.centre + top.size * 0.5;
    }
    for (const std::string& note : doc->project().migrationNotes) log.log(LogLevel::Warning, doc->project().file + ": " + note);
    log.log(LogLevel::Info, "opened " + doc->project().file);
    return doc;
}

bool saveDocument(Document& doc, LogContext& log, const std::string& asPath) {
    try {
        if (!asPath.empty()) {
            const std::string oldFile = doc.project().file;
            Project moved = relocatedProject(doc.project(), asPath, navmeshPathBeside(asPath));
            doc.navmesh.save(moved.navmeshPath());  // the mesh first: a project never refers to a missing mesh
            saveProject(moved, asPath);
            doc.projectDoc.relocate(moved);
            discardAutosave(oldFile);  // the edits now live in the new project
        } else {
            if (doc.navmesh.dirty()) doc.navmesh.save(doc.project().navmeshPath());
            Project saved = doc.project();
            saveProject(saved, saved.file);
        }
        doc.savedProjectJson = projectToJson(doc.project());
        doc.projectDirty = false;
        discardAutosave(doc.project().file);
        doc.statusOfJson.clear();
        log.log(LogLevel::Info, "saved " + doc.project().file);
        return true;
    } catch (const Error& e) {
        log.log(LogLevel::Error, std::string("save failed: ") + e.what());
        return false;
    }
}

void autosaveIfDue(Document& doc, LogContext& log, double intervalSeconds) {
    const auto now = std::chrono::steady_clock::now();
    if (!doc.dirty()) {
        doc.lastAutosave = now;  // the interval counts from the first unsaved edit
        return;
    }
    if (std::chrono::duration<double>(now - doc.lastAutosave).count() < intervalSeconds) return;
    doc.lastAutosave = now;
    try {
        writeAutosave(doc.project(), doc.navmesh.dirty() ? &doc.navmesh.mesh() : nullptr);
        log.log(LogLevel::Info, "autosaved the unsaved edits to " + autosavePath(doc.project().file));
    } catch (const Error& e) {
        log.log(LogLevel::Warning, std::string("autosave failed: ") + e.what());
    }
}

void editProject(Document& doc, ProjectEditRequest request) {
    if (doc.projectDoc.execute(std::move(request.command), request.continuesLast)) doc.journal.edited(EditJournal::Kind::Project);
    doc.projectDirty = projectToJson(doc.project()) != doc.savedProjectJson;
}

void applyRecoveredEdits(Document& doc, const RecoveredEdits& edits) {
    // The mesh's step enters the journal with the frame's other mesh edits (editor_app's recordEdits).
    if (edits.navmesh) doc.navmesh.execute(replaceMesh(*edits.navmesh, "Recover autosaved mesh"));
    editProject(doc, {replaceContent(doc.project(), edits.project, "Recover autosaved edits"), false});
}

}  // namespace foldvr::gui
