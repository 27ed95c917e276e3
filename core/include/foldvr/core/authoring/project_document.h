#pragma once
// The project open in the editor, edited through commands as NavMeshDocument edits M (navmesh_edit.h): each command
// replaces one part of the project (a stage's parameters, the room, or every part when autosaved edits are
// recovered) and keeps what it replaced, so undo restores it exactly and never touches the file paths. A command that
// continues the last one (a slider dragged over several frames, the room dragged in the top view) is absorbed into
// it: one undo step per gesture. The editor's panels produce commands; they never write the project.
#include <memory>
#include <string>
#include <vector>

#include "foldvr/core/project/project.h"

namespace foldvr {

class ProjectCommand {
public:
    virtual ~ProjectCommand() = default;
    virtual const std::string& name() const = 0;
    virtual void apply(Project& project) const = 0;
    virtual void revert(Project& project) const = 0;
    // When `next` edits the same part, this command takes next's result (and returns true): the two are one step.
    virtual bool absorb(const ProjectCommand& next) = 0;
};

// The parameters of one stage set to `after` (the group is chosen by its type).
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const BakeParameters& after);
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const FoldParameters& after);
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const RenderParameters& after);
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const WalkParameters& after);
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const EvaluationParameters& after);
// The physical space moved, turned or resized.
std::unique_ptr<ProjectCommand> setRoom(const Project& current, const PhysicalSpace& after);
// Every part but the file's own path (autosave recovery): scene, mesh, room and all parameters.
std::unique_ptr<ProjectCommand> replaceContent(const Project& current, const Project& after, std::string name);

class ProjectDocument {
public:
    ProjectDocument() = default;
    explicit ProjectDocument(Project project, size_t maxSteps = 500) : project_(std::move(project)), maxSteps_(maxSteps) {}

    const Project& project() const { return project_; }
    // Applies the command. With `continuesLast`, the last step absorbs it when it edits the same part (no new
    // step; the redo history is dropped either way). Returns whether a new undo step was made.
    bool execute(std::unique_ptr<ProjectCommand> command, bool continuesLast = false);
    bool undo();  // false when there is nothing to undo
    bool redo();
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoName() const { return undo_.empty() ? "" : undo_.back()->name(); }
    std::string redoName() const { return redo_.empty() ? "" : redo_.back()->name(); }
    // Changes with every execute, undo and redo: what depends on the project is worked out again when it moves.
    long long revision() const { return revision_; }
    // Save As: the project now lives in another file (its paths rewritten); the history stays valid, since no
    // command touches the paths.
    void relocate(Project moved) { project_ = std::move(moved), ++revision_; }

private:
    Project project_;
    size_t maxSteps_ = 500;
    std::vector<std::unique_ptr<ProjectCommand>> undo_, redo_;
    long long revision_ = 0;
};

}  // namespace foldvr
