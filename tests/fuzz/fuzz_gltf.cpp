// Fuzz target: a glTF or GLB scene from bytes (external files resolve nowhere).
#include "foldvr/core/scene/gltf_loader.h"
#include "fuzz_context.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    return foldvr::fuzz::run("fuzz_gltf", [&] {
        foldvr::fuzz::SilentContext context;
        foldvr::GltfLoadOptions options;
        options.maxTriangles = 1'000'000;  // keeps each run short; the limit itself is what is exercised
        options.maxTextureSide = 256;
        foldvr::parseGltf(foldvr::fuzz::bytesOf(data, size), "/nonexistent-fuzz-folder", "fuzz.gltf", context, options);
    });
}
