// The project edited through commands (project_document.h).
#include "foldvr/core/authoring/project_document.h"

#include <utility>

namespace foldvr {
namespace {

// One part of the project (a member of Project) replaced, with what it replaced.
template <class Part> class SetPart final : public ProjectCommand {
public:
    SetPart(Part Project::*member, Part before, Part after, std::string name)
        : member_(member), before_(std::move(before)), after_(std::move(after)), name_(std::move(name)) {}
    const std::string& name() const override { return name_; }
    void apply(Project& project) const override { project.*member_ = after_; }
    void revert(Project& project) const override { project.*member_ = before_; }
    bool absorb(const ProjectCommand& next) override {
        const auto* same = dynamic_cast<const SetPart*>(&next);
        if (!same || same->member_ != member_) return false;
        after_ = same->after_;
        return true;
    }

private:
    Part Project::*member_;
    Part before_, after_;
    std::string name_;
};

template <class Part>
std::unique_ptr<ProjectCommand> setPart(const Project& current, Part Project::*member, const Part& after, const char* name) {
    return std::make_unique<SetPart<Part>>(member, current.*member, after, name);
}

// Every part but the file: the project as `after` with `current`'s file and reading notes.
class ReplaceContent final : public ProjectCommand {
public:
    ReplaceContent(Project before, Project after, std::string name)
        : before_(std::move(before)), after_(std::move(after)), name_(std::move(name)) {}
    const std::string& name() const override { return name_; }
    void apply(Project& project) const override { assign(project, after_); }
    void revert(Project& project) const override { assign(project, before_); }
    bool absorb(const ProjectCommand&) override { return false; }

private:
    static void assign(Project& project, const Project& content) {
        Project next = content;
        next.file = project.file;
        next.migrationNotes = project.migrationNotes;
        project = std::move(next);
    }
    Project before_, after_;
    std::string name_;
};

}  // namespace

std::unique_ptr<ProjectCommand> setParameters(const Project& current, const BakeParameters& after) {
    return setPart(current, &Project::bake, after, "Edit feature-map parameters");
}
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const FoldParameters& after) {
    return setPart(current, &Project::fold, after, "Edit folding parameters");
}
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const RenderParameters& after) {
    return setPart(current, &Project::render, after, "Edit rendering parameters");
}
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const WalkParameters& after) {
    return setPart(current, &Project::walk, after, "Edit walkthrough parameters");
}
std::unique_ptr<ProjectCommand> setParameters(const Project& current, const EvaluationParameters& after) {
    return setPart(current, &Project::evaluation, after, "Edit evaluation parameters");
}
std::unique_ptr<ProjectCommand> setRoom(const Project& current, const PhysicalSpace& after) {
    return setPart(current, &Project::space, after, "Edit physical space");
}
std::unique_ptr<ProjectCommand> replaceContent(const Project& current, const Project& after, std::string name) {
    return std::make_unique<ReplaceContent>(current, after, std::move(name));
}

bool ProjectDocument::execute(std::unique_ptr<ProjectCommand> command, bool continuesLast) {
    command->apply(project_);
    ++revision_;
    redo_.clear();
    if (continuesLast && !undo_.empty() && undo_.back()->absorb(*command)) return false;
    undo_.push_back(std::move(command));
    if (undo_.size() > maxSteps_) undo_.erase(undo_.begin());
    return true;
}

bool ProjectDocument::undo() {
    if (undo_.empty()) return false;
    undo_.back()->revert(project_);
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    ++revision_;
    return true;
}

bool ProjectDocument::redo() {
    if (redo_.empty()) return false;
    redo_.back()->apply(project_);
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    ++revision_;
    return true;
}

}  // namespace foldvr
