#pragma once
// A one-line terminal progress bar: "[####......] 12/420 viewpoints  0:05 elapsed  ~1:10 left".
#include <chrono>
#include <memory>
#include <string>

#include "foldvr/core/project/context.h"

namespace foldvr::cli {

class ProgressBar {
public:
    explicit ProgressBar(std::string unit) : unit_(std::move(unit)), start_(std::chrono::steady_clock::now()) {}
    // Redraws on stderr at most ten times a second, and at the end; total 0: open-ended, a count of steps.
    void update(size_t done, size_t total);
    void finish();                           // ends the line
    double elapsedSeconds() const;

private:
    std::string unit_;
    std::chrono::steady_clock::time_point start_, lastDraw_{};
};

// Installs a SIGINT (Ctrl-C) handler for the lifetime of the object; interrupted() tells whether it fired.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    static bool interrupted();
};

// A console context for the long commands: one progress bar per stage name (renamed by `label` where given), and
// Ctrl-C (InterruptGuard) turned into a cancel request the stage polls.
class StageConsole : public ConsoleContext {
public:
    explicit StageConsole(bool verbose = false) : ConsoleContext(verbose) {}
    void progress(const std::string& stage, size_t done, size_t total) override;
    void done();  // finishes the current bar

private:
    std::string current_;
    std::unique_ptr<ProgressBar> bar_;
};

}  // namespace foldvr::cli
