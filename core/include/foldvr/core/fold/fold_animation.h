#pragma once
// The editor's folding view (docs/editor.md): one FoldSolver run on a worker thread that the UI runs, pauses, steps and
// resets, reading snapshots of its state without waiting for a step to finish (a step of the 3,200-mass sample takes
// tens of milliseconds, longer than a frame). Headless, so its behaviour is tested without a window.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/fold/mass_spring.h"

namespace foldvr {

struct FoldSnapshot {
    std::vector<glm::dvec2> positions;   // masses, physical top view
    std::vector<double> massAngleChange; // mean angle change (degrees) of the spring pairs centred on each mass
    size_t iterations = 0;
    double energy = 0.0;
    double averageAngleChange = 0.0;     // degrees, over all spring pairs
    bool running = false;                // stepping on its own (not paused)
    bool finished = false;
    bool converged = false;
    std::string problem;
    // One entry per step taken, for the live plot.
    std::vector<float> energyHistory, angleHistory;
};

class FoldAnimation {
public:
    // Copies the system; the solver starts paused at its initial state.
    FoldAnimation(MassSpringSystem system, const PhysicalSpace& space, const FoldParameters& params, double stiffness);
    ~FoldAnimation();  // stops the worker
    FoldAnimation(const FoldAnimation&) = delete;
    FoldAnimation& operator=(const FoldAnimation&) = delete;

    void run();    // step continuously until finished or paused
    void pause();  // after the step in progress
    void step();   // one step (pauses first)
    void reset();  // back to the initial state, paused
    // Blocks until no step is in progress or queued (tests; the UI never calls it).
    void waitIdle();

    FoldSnapshot snapshot() const;
    const MassSpringSystem& system() const { return system_; }
    double stiffness() const { return stiffness_; }

private:
    void work();
    void publish();  // under mutex_

    const MassSpringSystem system_;
    const PhysicalSpace space_;
    const FoldParameters params_;
    const double stiffness_;
    std::unique_ptr<FoldSolver> solver_;  // touched by the worker only, except in reset() while idle
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    bool running_ = false, quit_ = false, busy_ = false, resetRequested_ = false;
    int pendingSteps_ = 0;
    FoldSnapshot snapshot_;
    std::thread worker_;
};

}  // namespace foldvr
