#pragma once
// The part of the map beyond M that depends on M alone (BezierMap::blendFrom: the searches for a point's region
// and its blend), found once for every folding of one M that `foldvr evaluate` scores. Those searches were most of
// the redirected scene's global step and of delta_g, and evaluate scores six foldings of one M; each folding then
// adds only its patches and rigid frames (BezierMap::mapBlended), bit for bit what mapFrom gives.
// Thread-safe (the stages map in parallel); bounded: past kMaxEntries points are mapped without being kept.
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <unordered_map>

#include <glm/vec2.hpp>

#include "foldvr/runtime/bezier_map.h"

namespace foldvr {

// A top-view point by its exact coordinates and the home quad it is mapped from: what the map's caches key by
// (this one, and delta_g's per block of triangles), so a hit returns what mapping it again would.
struct PointHome {
    double x, z;
    int home;
    bool operator==(const PointHome& o) const { return x == o.x && z == o.z && home == o.home; }
};
struct PointHomeHash {
    size_t operator()(const PointHome& k) const;
};

class MapBlendCache {
public:
    // About 0.6 GB at the most (a point and its blend take about 150 bytes).
    static constexpr size_t kMaxEntries = size_t(1) << 22;

    // map.mapFrom(home, p); `map` must be a folding of the M the cache was first used with (checked).
    glm::dvec2 mapFrom(const BezierMap& map, int home, glm::dvec2 p);
    // map.mapFromQuad(home, p) and map.mapFrom(home, p) together (the redirected scene's global step needs both).
    glm::dvec2 mapFrom(const BezierMap& map, int home, glm::dvec2 p, int& nearest);

private:
    struct Shard {
        std::mutex mutex;
        std::unordered_map<PointHome, BezierMap::Blend, PointHomeHash> blends;
    };
    void checkMesh(const BezierMap& map);

    static constexpr size_t kShards = 64;
    std::array<Shard, kShards> shards_;
    std::mutex meshMutex_;
    std::uint64_t meshFingerprint_ = 0;  // of M's quads (their M nets); 0 until first used
    std::atomic<size_t> entries_{0};
    std::atomic<const BezierMap*> checked_{nullptr};  // the map checked last
};

}  // namespace foldvr
