// Project undo by JSON snapshots (project_history.h).
#include "foldvr/core/authoring/project_history.h"

namespace foldvr {

void ProjectHistory::restore(Project& project, const std::string& json) {
    const std::string file = project.file;
    project = parseProject(json, file);
    project.file = file;
}

void ProjectHistory::record(const Project& before, std::string name) {
    undo_.push_back({projectToJson(before), std::move(name)});
    if (undo_.size() > maxSteps_) undo_.erase(undo_.begin());
    redo_.clear();
}

bool ProjectHistory::undo(Project& project) {
    if (undo_.empty()) return false;
    Step step = std::move(undo_.back());
    undo_.pop_back();
    redo_.push_back({projectToJson(project), step.name});
    restore(project, step.json);
    return true;
}

bool ProjectHistory::redo(Project& project) {
    if (redo_.empty()) return false;
    Step step = std::move(redo_.back());
    redo_.pop_back();
    undo_.push_back({projectToJson(project), step.name});
    restore(project, step.json);
    return true;
}

}  // namespace foldvr
