#pragma once
// The editor's background stages (docs/editor.md "Jobs"): `foldvr bake` (bakeProject) and `foldvr fold` (foldProject)
// for the saved project on a worker thread, started and cancelled from the Project panel, their progress in the
// status bar and their messages in the log. One job at a time: both stages use every core.
#include <functional>
#include <memory>
#include <string>

#include "foldvr/core/authoring/background_job.h"
#include "foldvr/core/project/project.h"

namespace foldvr::gui {

class StageJobs {
public:
    explicit StageJobs(std::function<void(const std::string&)> log) : log_(std::move(log)) {}

    // The Bake and Fold buttons, or Cancel while a job runs. `unsaved` blocks a start: the stages read the files as
    // saved.
    void drawControls(const Project& project, bool unsaved);
    void startBake(const Project& project);
    void startFold(const Project& project);
    // Takes the job's news into the log; true once, on the frame the job ended (results may have changed on disk).
    bool poll();
    bool running() const { return job_ != nullptr; }
    void cancel() { if (job_) job_->cancel(); }
    std::string label() const;  // for the status bar, empty when idle
    float progress() const { return progress_; }

private:
    void start(const std::string& name, std::function<void(Context&)> work);

    std::function<void(const std::string&)> log_;
    std::unique_ptr<BackgroundJob> job_;
    std::string stage_;
    float progress_ = 0.0f;
};

}  // namespace foldvr::gui
