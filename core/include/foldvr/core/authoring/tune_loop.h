#pragma once
// The editor's live retune (docs/editor.md "Live retune"; docs/method.md "Tune and see"): a TuneSession on a
// worker thread that follows the project as it is edited. Edits coalesce: a new edit cancels the update in flight
// and the next starts once the project has stayed the same for a moment (a dragged slider's values give one
// update); each update starts from the current result and writes the feature map and folding into the project's
// results folder (fresh for the project as edited). A project already computed (an undo, a slider dragged back)
// is restored from the results kept without recomputing. Core, with no GUI, so that tests drive it as the editor does.
#include <deque>
#include <memory>
#include <string>

#include "foldvr/core/authoring/background_job.h"
#include "foldvr/core/project/project.h"

namespace foldvr {

class TuneSession;

class TuneLoop {
public:
    // Starts the session in the background: a bake that kept its terms, then a fold from M (as foldvr fold).
    explicit TuneLoop(const Project& project, double settleSeconds = 0.25, size_t keptResults = 8);
    ~TuneLoop();  // cancels and joins

    // The project as edited now (call every frame, with a steady clock in seconds).
    void request(const Project& edited, double now);
    // Finishes what ended and starts what is due; true when new results were written this call.
    bool poll(double now);
    // Blocks until nothing runs or is due (tests); returns whether the last update succeeded.
    bool settle();

    enum class State { Starting, UpToDate, Stale, Failed };
    State state() const { return state_; }
    // One line for the status: what is shown, what is being computed, or why it failed.
    std::string message() const;
    // Updates solved / restored from the kept results, since the loop started.
    size_t updatesComputed() const { return computed_; }
    size_t updatesRestored() const { return restored_; }

private:
    struct Kept;
    void startSession(const Project& project);
    void startUpdate(const Project& project);
    bool restoreKept(const std::string& json);

    double settleSeconds_;
    size_t keptLimit_;
    std::shared_ptr<TuneSession> session_;  // touched by the UI thread only while no job runs
    std::shared_ptr<std::shared_ptr<TuneSession>> pendingSession_;  // filled by the starting job
    std::unique_ptr<BackgroundJob> job_;
    std::string jobJson_;                   // the project the running job computes
    std::string shownJson_;                 // the project the session holds (and the results folder shows)
    Project target_;                        // the latest request
    std::string targetJson_;
    double lastChange_ = 0.0;
    State state_ = State::Starting;
    std::string failure_;
    std::deque<std::unique_ptr<Kept>> kept_;  // most recent first
    size_t computed_ = 0, restored_ = 0;
};

}  // namespace foldvr
