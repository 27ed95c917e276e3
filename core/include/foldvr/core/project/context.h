#pragma once
// The context handed to every long stage (Recast's rcContext, Tracy's load progress): it carries logging,
// progress and cancellation, so the same stage code feeds the terminal's progress bar and the editor's log panel.
#include <atomic>
#include <string>

namespace foldvr {

enum class LogLevel { Info, Warning, Error };

class Context {
public:
    virtual ~Context() = default;
    virtual void log(LogLevel level, const std::string& message) = 0;
    // `done` of `total` units of `stage` finished; total may be 0 when unknown.
    virtual void progress(const std::string& stage, size_t done, size_t total) { (void)stage; (void)done; (void)total; }
    // Stages poll this between units of work and throw foldvr::Cancelled when it is true.
    virtual bool cancelRequested() const { return cancel_.load(std::memory_order_relaxed); }
    void requestCancel() { cancel_.store(true, std::memory_order_relaxed); }
    // Throws Cancelled if a cancel was requested.
    void throwIfCancelled() const;

    void info(const std::string& m) { log(LogLevel::Info, m); }
    void warn(const std::string& m) { log(LogLevel::Warning, m); }

private:
    std::atomic<bool> cancel_{false};
};

// Writes warnings and errors to stderr (info too when verbose). Used by the subcommands.
class ConsoleContext : public Context {
public:
    explicit ConsoleContext(bool verbose = false) : verbose_(verbose) {}
    void log(LogLevel level, const std::string& message) override;

private:
    bool verbose_;
};

// For work a stage runs on another thread: messages go to the parent (serialised), progress is dropped (the
// parent reports its own), and a cancel of the parent cancels the child too.
class ChildContext : public Context {
public:
    explicit ChildContext(Context& parent) : parent_(parent) {}
    void log(LogLevel level, const std::string& message) override;
    bool cancelRequested() const override { return parent_.cancelRequested() || Context::cancelRequested(); }

private:
    Context& parent_;
};

// Keeps every message; for tests and for callers that show messages later.
class RecordingContext : public Context {
public:
    void log(LogLevel level, const std::string& message) override;
    std::string warnings;  // one warning a line
    std::string infos;
    std::string errors;
};

}  // namespace foldvr
