#include "foldvr/core/features/feature_map_io.h"

#include <cstring>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/binary_io.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr char kMagic[8] = {'F', 'O', 'L', 'D', 'V', 'R', 'F', 'M'};
constexpr size_t kHeaderSize = 8 + 4 + 4 + 4 + 8 + 8 + 8;  // magic, version, page size, pages, texels, used, charts

template <class T> void put(std::string& out, T value) { out.append(reinterpret_cast<const char*>(&value), sizeof value); }
template <class T> T get(const std::string& in, size_t& at) {
    T value;
    std::memcpy(&value, in.data() + at, sizeof value);
    at += sizeof value;
    return value;
}

}  // namespace

void saveFeatureMap(const std::string& path, const Atlas& atlas, const FeatureMap& map) {
    const size_t texels = atlas.texelTriangle.size();
    FOLDVR_CHECK(map.f.size() == texels && map.g.size() == texels, "feature map does not match its atlas");
    std::string bytes(kMagic, 8);
    put(bytes, kFeatureMapFormatVersion);
    put(bytes, std::uint32_t(atlas.pageSize));
    put(bytes, std::uint32_t(atlas.pageCount));
    put(bytes, std::uint64_t(texels));
    put(bytes, std::uint64_t(atlas.usedTexels));
    put(bytes, std::uint64_t(atlas.chartCount));
    bytes.append(reinterpret_cast<const char*>(map.f.data()), texels * sizeof(float));
    bytes.append(reinterpret_cast<const char*>(map.g.data()), texels * sizeof(float));
    put(bytes, fnv1a64(bytes.data(), bytes.size()));
    writeFileAtomically(path, bytes);
}

FeatureMapFile loadFeatureMap(const std::string& path) { return decodeFeatureMap(readWholeFile(path), path); }

FeatureMapFile decodeFeatureMap(const std::string& bytes, const std::string& path) {
    if (bytes.size() < kHeaderSize + 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw InputError(path, "not a FoldVR feature map (bad header)");
    size_t at = 8;
    const auto version = get<std::uint32_t>(bytes, at);
    if (version != kFeatureMapFormatVersion)
        throw InputError(path, "feature map version " + std::to_string(version) + " is not supported (expected " +
                                   std::to_string(kFeatureMapFormatVersion) + "); bake again");
    FeatureMapFile file;
    file.pageSize = get<std::uint32_t>(bytes, at);
    file.pageCount = get<std::uint32_t>(bytes, at);
    const auto texels = get<std::uint64_t>(bytes, at);
    file.usedTexels = get<std::uint64_t>(bytes, at);
    file.chartCount = get<std::uint64_t>(bytes, at);
    // Check the declared size against the file before allocating anything.
    if (std::uint64_t(file.pageSize) * file.pageSize * file.pageCount != texels || texels > (bytes.size() / 8))
        throw InputError(path, "feature map header is inconsistent with its size (truncated or corrupt)");
    if (bytes.size() != kHeaderSize + texels * 8 + 8) throw InputError(path, "feature map is truncated or has trailing data");
    size_t checksumAt = bytes.size() - 8;
    if (get<std::uint64_t>(bytes, checksumAt) != fnv1a64(bytes.data(), bytes.size() - 8))
        throw InputError(path, "feature map checksum mismatch (the file is corrupt); bake again");
    // (An empty scene's map has no texels: its vectors have no storage, and memcpy must not see their null data().)
    file.map.f.resize(texels);
    file.map.g.resize(texels);
    if (texels > 0) {
        std::memcpy(file.map.f.data(), bytes.data() + kHeaderSize, texels * sizeof(float));
        std::memcpy(file.map.g.data(), bytes.data() + kHeaderSize + texels * 4, texels * sizeof(float));
    }
    return file;
}

bool matchesAtlas(const FeatureMapFile& file, const Atlas& atlas) {
    return file.pageSize == std::uint32_t(atlas.pageSize) && file.pageCount == std::uint32_t(atlas.pageCount) &&
           file.usedTexels == atlas.usedTexels && file.chartCount == atlas.chartCount;
}

}  // namespace foldvr
