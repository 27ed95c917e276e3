#pragma once
// The baked feature map on disk: "<project>.d/feature_map.bin" (docs/formats.md). The atlas layout itself is not
// stored: it is rebuilt from the scene, deterministically, and the file records its shape so a mismatch is caught.
#include <cstdint>
#include <string>

#include "foldvr/core/features/feature_bake.h"

namespace foldvr {

inline constexpr std::uint32_t kFeatureMapFormatVersion = 1;

struct FeatureMapFile {
    std::uint32_t pageSize = 0, pageCount = 0;
    std::uint64_t usedTexels = 0, chartCount = 0;
    FeatureMap map;
};

// Atomic write.
void saveFeatureMap(const std::string& path, const Atlas& atlas, const FeatureMap& map);
// Throws InputError naming the file for a missing, truncated, corrupted (checksum) or wrong-version file.
FeatureMapFile loadFeatureMap(const std::string& path);
// The same from the file's bytes; `path` names them in errors.
FeatureMapFile decodeFeatureMap(const std::string& bytes, const std::string& path);
// True when the file was made for this atlas layout.
bool matchesAtlas(const FeatureMapFile& file, const Atlas& atlas);

}  // namespace foldvr
