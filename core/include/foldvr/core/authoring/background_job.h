#pragma once
// A long stage (a fold, a bake) run on a worker thread for the editor (docs/editor.md "Jobs"): the UI thread reads its
// progress and log lines every frame without waiting, and may cancel it; the job's Context is what the stage
// polls, so cancelling stops it at its next check and nothing half-written is left (the stages write atomically).
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "foldvr/core/project/context.h"

namespace foldvr {

class BackgroundJob {
public:
    enum class State { Running, Succeeded, Failed, Cancelled };
    struct Status {
        State state = State::Running;
        std::string stage;         // of the last progress report
        size_t done = 0, total = 0;
        std::string error;         // Failed: the error's message
        std::vector<std::string> newLines;  // log lines since the previous status() call
    };

    // The worker's scheduling niceness (Linux nice values; the UI thread keeps 0). Threads the work starts inherit it.
    static constexpr int kNiceness = 10;

    // Starts `work` at once on a thread of its own. `name` is for the UI ("fold", "bake").
    BackgroundJob(std::string name, std::function<void(Context&)> work);
    ~BackgroundJob();  // cancels and joins
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    const std::string& name() const { return name_; }
    void cancel() { context_.requestCancel(); }
    Status status();      // takes the new log lines
    bool finished();      // not Running
    void wait();          // blocks until the work returned (tests)

private:
    class JobContext : public Context {
    public:
        explicit JobContext(BackgroundJob& job) : job_(job) {}
        void log(LogLevel level, const std::string& message) override;
        void progress(const std::string& stage, size_t done, size_t total) override;

    private:
        BackgroundJob& job_;
    };

    std::string name_;
    std::mutex mutex_;
    Status status_;
    JobContext context_{*this};
    std::thread worker_;
};

}  // namespace foldvr
