#include "foldvr/core/redirection/mesh_search_cache.h"

#include <cstring>

#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

size_t PointHomeHash::operator()(const PointHome& k) const {
    std::uint64_t x, z;
    std::memcpy(&x, &k.x, sizeof x);
    std::memcpy(&z, &k.z, sizeof z);
    std::uint64_t h = x * 0x9E3779B97F4A7C15ull;
    h ^= (z + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2)) * 0xC2B2AE3D27D4EB4Full;
    return size_t(h ^ (std::uint64_t(std::uint32_t(k.home)) * 0x165667B19E3779F9ull));
}

void MeshSearchCache::checkMesh(const BezierMap& map) {
    // FNV-1a over the M nets' bytes: a folding of another M would get blends of the wrong quads.
    std::uint64_t h = 0xcbf29ce484222325ull ^ map.quadCount();
    for (size_t f = 0; f < map.quadCount(); ++f) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(map.netM(int(f)).p.data());
        for (size_t i = 0; i < sizeof(BezierNet); ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
    }
    h |= 1;  // never 0, which means unset
    const std::lock_guard<std::mutex> lock(meshMutex_);
    if (meshFingerprint_ == 0) meshFingerprint_ = h;
    FOLDVR_CHECK(meshFingerprint_ == h, "a map blend cache serves the foldings of one navigation mesh");
}

glm::dvec2 MeshSearchCache::mapFrom(const BezierMap& map, int home, glm::dvec2 p) {
    int nearest = -1;
    return mapFrom(map, home, p, nearest);
}

glm::dvec2 MeshSearchCache::mapFrom(const BezierMap& map, int home, glm::dvec2 p, int& nearest) {
    // Each folding's map is checked once (by address: a map of another M at the address of a destroyed one would
    // pass unchecked, which only a misuse across meshes could do).
    if (checked_.load(std::memory_order_acquire) != &map) {
        checkMesh(map);
        checked_.store(&map, std::memory_order_release);
    }
    // On M inside the home, the search is a handful of quads: not worth keeping.
    if (map.distanceTo(home, p) == 0.0) {
        nearest = map.mapFromQuad(home, p);
        return map.mapAtNearest(nearest, p);
    }
    const PointHome key{p.x, p.y, home};
    Shard& shard = shards_[PointHomeHash{}(key) % kShards];
    const BezierMap::Blend* kept = nullptr;
    {
        const std::lock_guard<std::mutex> lock(shard.mutex);
        const auto found = shard.blends.find(key);
        if (found != shard.blends.end()) kept = &found->second;
    }
    // Outside the lock: entries are never erased, and an insertion (even a rehash) leaves them where they are.
    if (kept) {
        nearest = kept->nearest;
        return map.mapBlended(*kept, p);
    }
    BezierMap::Blend blend = map.blendFrom(home, p);
    nearest = blend.nearest;
    const glm::dvec2 mapped = map.mapBlended(blend, p);
    if (entries_.load(std::memory_order_relaxed) < kMaxEntries) {
        const std::lock_guard<std::mutex> lock(shard.mutex);
        if (shard.blends.try_emplace(key, std::move(blend)).second) entries_.fetch_add(1, std::memory_order_relaxed);
    }
    return mapped;
}

const PiecesOnM& MeshSearchCache::pieces(const BezierMap& map, const Scene& scene, double maxEdge, double homeRadius,
                                         const std::function<PiecesOnM()>& make) {
    checkMesh(map);
    const std::lock_guard<std::mutex> lock(piecesMutex_);
    const PiecesKey key{&scene, scene.triangleCount(), maxEdge, homeRadius};
    if (!pieces_ || !(piecesKey_ == key)) {
        pieces_ = std::make_unique<PiecesOnM>(make());
        piecesKey_ = key;
    }
    return *pieces_;
}

}  // namespace foldvr
