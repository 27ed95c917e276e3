// Fuzz target: a project file (JSON), and writing it back.
#include "foldvr/core/project/project.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    return foldvr::fuzz::run("fuzz_project", [&] {
        const foldvr::Project project = foldvr::parseProject(foldvr::fuzz::bytesOf(data, size), "fuzz.foldvr");
        // What was accepted must write back and read again to the same file.
        const std::string json = foldvr::projectToJson(project);
        if (foldvr::projectToJson(foldvr::parseProject(json, "fuzz.foldvr (rewritten)")) != json) std::abort();
    });
}
