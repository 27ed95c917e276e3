// The folding view's solver thread (fold_animation.h).
#include "foldvr/core/fold/fold_animation.h"

namespace foldvr {
namespace {

// The state of the solver as the UI draws it (computed on the worker, outside the lock).
FoldSnapshot describe(const MassSpringSystem& system, const FoldSolver& solver) {
    FoldSnapshot s;
    s.positions = solver.positions();
    const std::vector<double> change = pairAngleChanges(system, s.positions);
    s.massAngleChange.assign(system.massCount(), 0.0);
    std::vector<int> count(system.massCount(), 0);
    double sum = 0.0;
    for (size_t i = 0; i < change.size(); ++i) {
        const size_t c = size_t(system.pairs[i].centre);
        s.massAngleChange[c] += change[i];
        ++count[c];
        sum += change[i];
    }
    for (size_t m = 0; m < count.size(); ++m)
        if (count[m] > 0) s.massAngleChange[m] /= count[m];
    s.averageAngleChange = change.empty() ? 0.0 : sum / double(change.size());
    s.iterations = solver.iterations();
    s.energy = solver.energy();
    s.finished = solver.finished();
    s.converged = solver.converged();
    s.problem = solver.problem();
    return s;
}

}  // namespace

FoldAnimation::FoldAnimation(MassSpringSystem system, const PhysicalSpace& space, const FoldParameters& params,
                             double stiffness)
    : system_(std::move(system)), space_(space), params_(params), stiffness_(stiffness),
      solver_(std::make_unique<FoldSolver>(system_, space_, params_, stiffness_)) {
    snapshot_ = describe(system_, *solver_);
    worker_ = std::thread([this] { work(); });
}

FoldAnimation::~FoldAnimation() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

void FoldAnimation::run() {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
    wake_.notify_all();
}

void FoldAnimation::pause() {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    pendingSteps_ = 0;
}

void FoldAnimation::step() {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    ++pendingSteps_;
    wake_.notify_all();
}

void FoldAnimation::reset() {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    pendingSteps_ = 0;
    resetRequested_ = true;
    wake_.notify_all();
}

void FoldAnimation::waitIdle() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] {
        return !busy_ && !resetRequested_ && (snapshot_.finished || (!running_ && pendingSteps_ == 0));
    });
}

FoldSnapshot FoldAnimation::snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    FoldSnapshot s = snapshot_;
    s.running = running_ && !snapshot_.finished;
    return s;
}

void FoldAnimation::work() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!quit_) {
        if (resetRequested_) {
            lock.unlock();
            auto fresh = std::make_unique<FoldSolver>(system_, space_, params_, stiffness_);
            FoldSnapshot s = describe(system_, *fresh);
            lock.lock();
            solver_ = std::move(fresh);
            snapshot_ = std::move(s);
            resetRequested_ = false;
            idle_.notify_all();
            continue;
        }
        const bool wanted = running_ || pendingSteps_ > 0;
        if (!wanted || snapshot_.finished) {
            running_ = running_ && !snapshot_.finished;
            pendingSteps_ = 0;
            busy_ = false;
            idle_.notify_all();
            wake_.wait(lock);
            continue;
        }
        if (pendingSteps_ > 0) --pendingSteps_;
        busy_ = true;
        lock.unlock();
        solver_->step();
        FoldSnapshot s = describe(system_, *solver_);
        lock.lock();
        s.energyHistory = std::move(snapshot_.energyHistory);
        s.angleHistory = std::move(snapshot_.angleHistory);
        s.energyHistory.push_back(float(s.energy));
        s.angleHistory.push_back(float(s.averageAngleChange));
        snapshot_ = std::move(s);
        busy_ = false;
        idle_.notify_all();
    }
}

}  // namespace foldvr
