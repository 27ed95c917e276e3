// Fuzz target: the baked feature map (atlas layers f and g).
#include "foldvr/feature_map_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    return foldvr::fuzz::run("fuzz_feature_map", [&] { foldvr::decodeFeatureMap(foldvr::fuzz::bytesOf(data, size), "fuzz.bin"); });
}
