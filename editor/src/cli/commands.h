#pragma once
// The subcommands of `foldvr`. Each parses its own options and returns the process exit code:
// 0 success, 1 runtime or input error (one line on stderr naming the file and the problem), 2 usage error.
#include <cstddef>
#include <string>

namespace foldvr::cli {

int runInfo(int argc, char** argv);
int runNew(int argc, char** argv);
int runRender(int argc, char** argv);
int runBake(int argc, char** argv);
int runBench(int argc, char** argv);
int runFold(int argc, char** argv);
int runWalk(int argc, char** argv);
int runSimulate(int argc, char** argv);
int runNavMesh(int argc, char** argv);
int runEvaluate(int argc, char** argv);
int runExport(int argc, char** argv);
int runPlay(int argc, char** argv);
int runEditor(int argc, char** argv);

// `foldvr bench viewport` (cmd_bench_viewport.cpp), dispatched by runBench.
int runBenchViewport(const std::string& projectPath, size_t views, int width, int height);
int runBenchPreview(const std::string& projectPath);  // cmd_bench_preview.cpp
int runBenchTune(const std::string& projectPath);     // cmd_bench_tune.cpp

}  // namespace foldvr::cli
