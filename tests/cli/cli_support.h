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

// Any command line, through the shell.
inline CommandResult runCommand(const std::string& commandLine) {
    const std::string command = commandLine + " 2>&1";
    CommandResult r;
    FILE* pipe = popen(command.c_str(), "r");
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CommandResult runFoldvr(const std::string& arguments) { return runCommand(std::string(FOLDVR_EXECUTABLE) + " " + arguments); }

// A file of the bundled sample project.
inline std::string sample(const std::string& file) { return sourcePath("projects/underworks_warehouse/" + file).string(); }

}  // namespace foldvr::test
