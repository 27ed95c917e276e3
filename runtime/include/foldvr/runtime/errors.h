#pragma once
// Errors in three tiers (docs/architecture.md "Errors"):
//  1. FOLDVR_CHECK: a precondition that stays on in release builds; a failure is a bug and names file and line.
//  2. InputError: a file or value from outside is bad or unsupported; the message names the file and the problem.
//  3. Cancelled: the user stopped a long job; nothing half-written is left behind.
#include <stdexcept>
#include <string>

namespace foldvr {

// Base of every FoldVR error; what() is one line fit for the user.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad input: a missing, corrupt or unsupported file, or an invalid value in one. `file` may be empty for values
// that do not come from a file (command-line options).
class InputError : public Error {
public:
    InputError(const std::string& file, const std::string& problem)
        : Error(file.empty() ? problem : file + ": " + problem), file_(file), problem_(problem) {}
    const std::string& file() const { return file_; }
    const std::string& problem() const { return problem_; }

private:
    std::string file_;
    std::string problem_;
};

// A long job stopped by the user (Ctrl-C, the editor's Cancel button).
class Cancelled : public Error {
public:
    Cancelled() : Error("cancelled") {}
};

// A broken precondition inside FoldVR: a bug, not bad input.
class InternalError : public Error {
public:
    using Error::Error;
};

[[noreturn]] void throwCheckFailure(const char* condition, const char* file, int line, const std::string& message);

}  // namespace foldvr

// Stays on in release builds: cheap checks at module boundaries that name the broken condition.
#define FOLDVR_CHECK(condition, message)                                               \
    do {                                                                               \
        if (!(condition)) ::foldvr::throwCheckFailure(#condition, __FILE__, __LINE__, (message)); \
    } while (false)
