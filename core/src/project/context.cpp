#include "foldvr/core/project/context.h"

#include <cstdio>
#include <mutex>

#include "foldvr/runtime/errors.h"

namespace foldvr {

void Context::throwIfCancelled() const {
    if (cancelRequested()) throw Cancelled();
}

void ConsoleContext::log(LogLevel level, const std::string& message) {
    switch (level) {
        case LogLevel::Info:
            if (verbose_) std::fprintf(stderr, "%s\n", message.c_str());
            break;
        case LogLevel::Warning: std::fprintf(stderr, "warning: %s\n", message.c_str()); break;
        case LogLevel::Error: std::fprintf(stderr, "error: %s\n", message.c_str()); break;
    }
}

void ChildContext::log(LogLevel level, const std::string& message) {
    // One parent may have several children logging at once (the fold stage's two runs, with and without feature
    // guidance, on two threads); recursive because a child's parent may itself be a child.
    static std::recursive_mutex mutex;
    std::lock_guard<std::recursive_mutex> lock(mutex);
    parent_.log(level, message);
}

void RecordingContext::log(LogLevel level, const std::string& message) {
    std::string& sink = level == LogLevel::Info ? infos : level == LogLevel::Warning ? warnings : errors;
    sink += message;
    sink += '\n';
}

}  // namespace foldvr
