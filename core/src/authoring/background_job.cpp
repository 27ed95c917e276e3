// A stage on a worker thread with progress, log and cancel for the UI (background_job.h).
#include "foldvr/core/authoring/background_job.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "foldvr/runtime/errors.h"

namespace foldvr {

void BackgroundJob::JobContext::log(LogLevel level, const std::string& message) {
    const char* prefix = level == LogLevel::Error ? "error: " : level == LogLevel::Warning ? "warning: " : "";
    std::lock_guard<std::mutex> lock(job_.mutex_);
    job_.status_.newLines.push_back(job_.name_ + ": " + prefix + message);
}

void BackgroundJob::JobContext::progress(const std::string& stage, size_t done, size_t total) {
    std::lock_guard<std::mutex> lock(job_.mutex_);
    job_.status_.stage = stage;
    job_.status_.done = done;
    job_.status_.total = total;
}

BackgroundJob::BackgroundJob(std::string name, std::function<void(Context&)> work) : name_(std::move(name)) {
    worker_ = std::thread([this, work = std::move(work)] {
        // Below the UI thread: the stages use every core (llvmpipe's and OpenCV's threads, which they start from
        // here, inherit this), and the editor must keep drawing while they run. Linux takes a thread id here.
        setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), kNiceness);
        State end = State::Succeeded;
        std::string error;
        try {
            work(context_);
            if (context_.cancelRequested()) end = State::Cancelled;
        } catch (const Cancelled&) {
            end = State::Cancelled;
        } catch (const std::exception& e) {
            // An error of the job is reported, never thrown across the thread (the editor stays open).
            end = State::Failed;
            error = e.what();
        }
        std::lock_guard<std::mutex> lock(mutex_);
        status_.state = end;
        status_.error = error;
    });
}

BackgroundJob::~BackgroundJob() {
    cancel();
    wait();
}

BackgroundJob::Status BackgroundJob::status() {
    std::lock_guard<std::mutex> lock(mutex_);
    Status s = status_;
    status_.newLines.clear();
    return s;
}

bool BackgroundJob::finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_.state != State::Running;
}

void BackgroundJob::wait() {
    if (worker_.joinable()) worker_.join();
}

}  // namespace foldvr
