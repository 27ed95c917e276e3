// Fuzz target: the baked feature map (atlas layers f and g). Each input is decoded as it is, and once more with
// its trailing checksum recomputed, so that mutations also reach the checks behind the checksum.
#include <cstring>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/runtime/binary_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const std::string bytes = foldvr::fuzz::bytesOf(data, size);
    foldvr::fuzz::run("fuzz_feature_map", [&] { foldvr::decodeFeatureMap(bytes, "fuzz.bin"); });
    if (size < 8) return 0;
    std::string fixed = bytes;
    const std::uint64_t checksum = foldvr::fnv1a64(fixed.data(), fixed.size() - 8);
    std::memcpy(fixed.data() + fixed.size() - 8, &checksum, 8);
    return foldvr::fuzz::run("fuzz_feature_map", [&] { foldvr::decodeFeatureMap(fixed, "fuzz.bin (checksum fixed)"); });
}
