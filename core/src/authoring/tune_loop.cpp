// The editor's live retune (tune_loop.h).
#include "foldvr/core/authoring/tune_loop.h"

#include <chrono>
#include <thread>

#include "foldvr/core/authoring/tune_session.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

struct TuneLoop::Kept {
    std::string json;
    TuneSession::Snapshot snapshot;
};

TuneLoop::TuneLoop(const Project& project, double settleSeconds, size_t keptResults)
    : settleSeconds_(settleSeconds), keptLimit_(keptResults), target_(project), targetJson_(projectToJson(project)) {
    startSession(project);
}

TuneLoop::~TuneLoop() { job_.reset(); }  // BackgroundJob's destructor cancels and joins

void TuneLoop::startSession(const Project& project) {
    auto slot = std::make_shared<std::shared_ptr<TuneSession>>();
    jobJson_ = projectToJson(project);
    job_ = std::make_unique<BackgroundJob>("retune", [slot, project](Context& context) {
        auto session = std::make_shared<TuneSession>(project, context);
        session->save();
        *slot = std::move(session);
    });
    // The session is taken over when the job ends (poll); until then the slot is the worker's alone.
    pendingSession_ = slot;
}

void TuneLoop::startUpdate(const Project& project) {
    jobJson_ = projectToJson(project);
    std::shared_ptr<TuneSession> session = session_;
    job_ = std::make_unique<BackgroundJob>("retune", [session, project](Context& context) {
        session->retune(project, context);
        session->save();
    });
    state_ = State::Stale;
}

bool TuneLoop::restoreKept(const std::string& json) {
    for (auto it = kept_.begin(); it != kept_.end(); ++it) {
        if ((*it)->json != json) continue;
        session_->restore((*it)->snapshot);
        session_->save();  // a few files written: no solve
        std::unique_ptr<Kept> again = std::move(*it);
        kept_.erase(it);
        kept_.push_front(std::move(again));
        shownJson_ = json;
        ++restored_;
        return true;
    }
    return false;
}

void TuneLoop::request(const Project& edited, double now) {
    std::string json = projectToJson(edited);
    if (json == targetJson_) return;
    target_ = edited;
    targetJson_ = std::move(json);
    lastChange_ = now;
    // What runs now computes a project that is already out of date: stop it (it leaves the session as it was).
    if (job_ && jobJson_ != targetJson_ && session_) job_->cancel();
}

bool TuneLoop::poll(double now) {
    bool wrote = false;
    if (job_) {
        if (!job_->finished()) return false;
        const BackgroundJob::Status status = job_->status();
        job_.reset();
        if (pendingSession_) {
            session_ = std::move(*pendingSession_);
            pendingSession_.reset();
        }
        if (status.state == BackgroundJob::State::Succeeded) {
            shownJson_ = jobJson_;
            ++computed_;
            wrote = true;
            failure_.clear();
            kept_.push_front(std::make_unique<Kept>(Kept{shownJson_, session_->snapshot()}));
            while (kept_.size() > keptLimit_) kept_.pop_back();
        } else if (status.state == BackgroundJob::State::Failed) {
            failure_ = status.error;
            state_ = State::Failed;
            if (!session_) return false;  // the session never started: nothing to update until a new loop
            // An edit the session cannot follow (a layer setting): shown stays, until the project changes again.
            shownJson_ = jobJson_;
        }
    }
    if (!session_) return wrote;
    if (targetJson_ == shownJson_) {
        if (failure_.empty()) state_ = State::UpToDate;
        return wrote;
    }
    state_ = State::Stale;
    if (now - lastChange_ < settleSeconds_) return wrote;
    if (restoreKept(targetJson_)) {
        state_ = State::UpToDate;
        failure_.clear();
        return true;
    }
    failure_.clear();
    startUpdate(target_);
    return wrote;
}

bool TuneLoop::settle() {
    for (;;) {
        if (job_) job_->wait();
        poll(1e300);
        if (!job_) return state_ != State::Failed;
    }
}

std::string TuneLoop::message() const {
    switch (state_) {
        case State::Starting: return "live retune: starting (a fold from M)";
        case State::UpToDate: return "live retune: up to date";
        case State::Stale: return job_ ? "live retune: recomputing (the results shown are stale)" : "live retune: stale, waiting for the edit to settle";
        case State::Failed: return "live retune failed: " + failure_;
    }
    return {};
}

}  // namespace foldvr
