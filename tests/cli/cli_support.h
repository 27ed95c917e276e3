#pragma once
// Runs the foldvr executable for the CLI tests.
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "test_support.h"

namespace foldvr::test {

struct CommandResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

inline CommandResult runFoldvr(const std::string& arguments) {
    const std::string command = std::string(FOLDVR_EXECUTABLE) + " " + arguments + " 2>&1";
    CommandResult r;
    FILE* pipe = popen(command.c_str(), "r");
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

// A file of the bundled sample project.
inline std::string sample(const std::string& file) { return sourcePath("projects/underworks_warehouse/" + file).string(); }

}  // namespace foldvr::test
