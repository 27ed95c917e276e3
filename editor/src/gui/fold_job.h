#pragma once
// The editor's background fold (issue 7, "Jobs"): `foldvr fold` for the saved project (foldProject) on a worker
// thread, started and cancelled from the Project panel, its progress in the status bar and its messages in the log.
#include <functional>
#include <memory>
#include <string>

#include "foldvr/background_job.h"
#include "foldvr/project.h"

namespace foldvr::gui {

class FoldJob {
public:
    explicit FoldJob(std::function<void(const std::string&)> log) : log_(std::move(log)) {}

    // The Fold / Cancel button. `unsaved` blocks a start: the fold reads the files as saved.
    void drawControls(const Project& project, bool unsaved);
    // Takes the job's news into the log; true once, on the frame the job ended (results changed on disk).
    bool poll();
    bool running() const { return job_ != nullptr; }
    std::string label() const;  // for the status bar, empty when idle
    float progress() const { return progress_; }

private:
    std::function<void(const std::string&)> log_;
    std::unique_ptr<BackgroundJob> job_;
    std::string stage_;
    float progress_ = 0.0f;
};

}  // namespace foldvr::gui
