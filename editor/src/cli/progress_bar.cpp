#include "cli/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>

namespace foldvr::cli {
namespace {

std::atomic<bool> gInterrupted{false};
// A log file gets a line of an open-ended count every this many steps (a fold takes tens to hundreds).
constexpr size_t kOpenEndedLogEvery = 25;
void onInterrupt(int) { gInterrupted.store(true); }

std::string clock(double seconds) {
    const long s = long(seconds + 0.5);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
    return buffer;
}

}  // namespace

double ProgressBar::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::update(size_t done, size_t total) {
    const auto now = std::chrono::steady_clock::now();
    // A terminal gets a bar redrawn in place ten times a second; a log file a line every ten per cent.
    const bool terminal = ::isatty(STDERR_FILENO);
    if (total == 0) {  // open-ended work (an iterative solver's steps): a count, no bar, no estimate
        if (terminal ? now - lastDraw_ < std::chrono::milliseconds(100) : done % kOpenEndedLogEvery != 0) return;
        lastDraw_ = now;
        std::fprintf(stderr, "%s%s: %zu steps  %s elapsed%s", terminal ? "\r" : "", unit_.c_str(), done, clock(elapsedSeconds()).c_str(),
                     terminal ? "   " : "\n");
        std::fflush(stderr);
        return;
    }
    if (!terminal) {
        const size_t step = std::max<size_t>(1, total / 10);
        if (done % step != 0 && done != total) return;
    } else if (done < total && now - lastDraw_ < std::chrono::milliseconds(100)) {
        return;
    }
    lastDraw_ = now;
    constexpr int kWidth = 30;
    const double fraction = total ? double(done) / double(total) : 0.0;
    std::string bar(size_t(kWidth * fraction), '#');
    bar.resize(kWidth, '.');
    const double elapsed = elapsedSeconds();
    const std::string left = done > 0 && done < total ? "  ~" + clock(elapsed / double(done) * double(total - done)) + " left" : "";
    std::fprintf(stderr, "%s[%s] %zu/%zu %s  %s elapsed%s%s", terminal ? "\r" : "", bar.c_str(), done, total, unit_.c_str(),
                 clock(elapsed).c_str(), left.c_str(), terminal ? "   " : "\n");
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
}

InterruptGuard::InterruptGuard() {
    gInterrupted.store(false);
    std::signal(SIGINT, onInterrupt);
}

InterruptGuard::~InterruptGuard() { std::signal(SIGINT, SIG_DFL); }

bool InterruptGuard::interrupted() { return gInterrupted.load(); }

void StageConsole::progress(const std::string& stage, size_t done, size_t total) {
    if (stage != current_) {
        if (bar_) bar_->finish();
        bar_ = std::make_unique<ProgressBar>(stage == "sensitivity" ? "masses (sensitivity)" : stage == "bake" ? "viewpoints" : stage);
        current_ = stage;
    }
    bar_->update(done, total);
    if (InterruptGuard::interrupted()) requestCancel();
}

void StageConsole::done() {
    if (bar_) bar_->finish();
    bar_.reset();
    current_.clear();
}

}  // namespace foldvr::cli
